10 REM a menu with bad answers
20 PRINT "1) Add  2) Show  3) Quit"
30 INPUT "Choice";C
40 IF C<1 OR C>3 THEN PRINT "Please pick 1 to 3": GOTO 30
50 ON C GOSUB 100,200,300
60 GOTO 20
100 INPUT "Name, age";N$,A
110 PRINT "Added ";N$;" aged";A: RETURN
200 PRINT "Nothing to show": RETURN
300 PRINT "Bye": END
