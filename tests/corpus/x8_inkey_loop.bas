10 REM INKEY$ polling loop with a counter
20 PRINT "press keys"
30 N=0:W=0
40 K$=INKEY$
50 IF K$="" THEN W=W+1:IF W<50 THEN 40 ELSE 90
60 N=N+1:PRINT "key";N;ASC(K$);
70 IF K$="q" THEN 90
80 GOTO 40
90 PRINT:PRINT "keys";N;"waits";W
