10 REM a menu whose bad choices are trapped
20 ON ERROR GOTO 500
30 PRINT "1=square 2=root 3=inverse 0=quit"
40 INPUT "Choice, number";C,X
50 IF C=0 THEN END
60 ON C GOSUB 100,200,300
70 GOTO 40
100 PRINT X;"squared is";X*X: RETURN
200 PRINT "root of";X;"is";SQR(X): RETURN
300 PRINT "1/";X;"is";1/X: RETURN
500 PRINT "Sorry: error";ERR
510 RESUME 40
