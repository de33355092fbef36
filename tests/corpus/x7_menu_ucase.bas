10 REM a yes/no question that accepts Y, y, yes
20 FOR I=1 TO 4
30 INPUT "Continue (Y/N)";A$
40 A$=LEFT$(A$,1)
50 IF A$="y" THEN A$="Y"
60 IF A$="Y" THEN PRINT "going on" ELSE IF A$="N" THEN PRINT "stopping": END ELSE PRINT "Y or N please"
70 NEXT
