10 REM overflow in a loop, trapped
20 ON ERROR GOTO 100
30 X=1
40 FOR I=1 TO 50
50 X=X*10
60 NEXT
70 PRINT "never"
80 END
100 PRINT "Overflow after";I;"steps: err";ERR;"line";ERL
110 RESUME 80
