10 REM ON ERROR GOTO a line that does not exist, then an error
20 ON ERROR GOTO 500
30 PRINT "set"
40 Z=0: X=1/Z
50 PRINT "after"
