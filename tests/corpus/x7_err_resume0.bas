10 REM RESUME 0 retries the statement
20 ON ERROR GOTO 100
30 D=0
40 PRINT "try with D=";D;
50 PRINT 10/D
60 PRINT "ok"
70 END
100 PRINT " failed (";ERR;")"
110 D=D+2
120 RESUME 0
