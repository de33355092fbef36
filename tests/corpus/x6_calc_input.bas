10 REM simple calculator
20 INPUT "A, op, B";A,O$,B
30 IF O$="+" THEN R=A+B
40 IF O$="-" THEN R=A-B
50 IF O$="*" THEN R=A*B
60 IF O$="/" THEN IF B=0 THEN PRINT "divide by zero": GOTO 20 ELSE R=A/B
70 PRINT A;O$;B;"=";R
80 IF A<>0 THEN 20
