10 READ A$,B
20 IF A$="end" THEN 60
30 PRINT A$;B
40 GOTO 10
50 DATA one,1,"two words",2:REM not data
55 DATA "three",3,end,0
60 PRINT "done"
