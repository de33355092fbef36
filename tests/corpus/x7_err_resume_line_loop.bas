10 REM retry a calculation with RESUME line until it works
20 ON ERROR GOTO 100
30 D=-3
40 D=D+1
50 PRINT "1/";D;"=";1/D
60 IF D<2 THEN 40
70 END
100 PRINT "skip";D
110 RESUME 40
