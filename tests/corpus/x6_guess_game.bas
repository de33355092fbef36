10 REM number guessing with a fixed secret
20 S=37: N=0
30 INPUT "Your guess (1-100)";G
40 N=N+1
50 IF G<1 OR G>100 THEN PRINT "Out of range!": GOTO 30
60 IF G<S THEN PRINT "Higher": GOTO 30
70 IF G>S THEN PRINT "Lower": GOTO 30
80 PRINT "Got it in";N;"tries"
90 INPUT "Play again";A$
100 IF LEFT$(A$,1)="Y" THEN 20
110 PRINT "Goodbye"
