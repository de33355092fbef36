10 REM arithmetic quiz from DATA, answers typed
20 R=0
30 FOR Q=1 TO 5
40 READ A,O$,B
50 IF O$="+" THEN C=A+B ELSE IF O$="-" THEN C=A-B ELSE IF O$="*" THEN C=A*B ELSE C=A/B
60 PRINT "What is";A;O$;B;
70 INPUT X
80 IF ABS(X-C)<.01 THEN R=R+1: PRINT "Correct" ELSE PRINT "Wrong, it is";C
90 NEXT
100 PRINT USING "Score: #/5 = ###%";R;R*20
110 DATA 3,+,4,10,-,12,6,*,7,22,/,7,9,*,9
