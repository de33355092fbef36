10 REM a report at WIDTH 32 with zones
20 WIDTH 32
30 PRINT "Name","Score","Grade"
40 FOR I=1 TO 3: READ N$,S: PRINT N$,S,CHR$(65+(S<80)*-1+(S<60)*-1): NEXT
50 PRINT "A very long title that will not fit in 32 columns"
60 PRINT 1,2,3,4,5,6
70 DATA Alice,91,Bob,72,Cleo,40
