10 REM a menu with bad answers
20 PRINT "1) Add  2) List  3) Quit"
30 INPUT "Choice";C
40 IF C<1 OR C>3 OR C<>INT(C) THEN PRINT "Please type 1, 2 or 3": GOTO 30
50 ON C GOSUB 100,200,300
60 IF C<>3 THEN 20
70 END
100 INPUT "Name";N$: L$=L$+N$+";": RETURN
200 PRINT "List: ";L$: RETURN
300 PRINT "Bye": RETURN
