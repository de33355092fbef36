10 REM a quiz read from DATA
20 S=0: N=0
30 READ Q$: IF Q$="END" THEN 120
40 READ A$
50 N=N+1
60 PRINT "Q";N;": ";Q$;
70 INPUT R$
80 IF R$=A$ THEN PRINT "Right!": S=S+1: GOTO 30
90 PRINT "No, it is ";A$
100 GOTO 30
120 PRINT "You got";S;"of";N;USING " (###%)";100*S/N
130 DATA "Capital of France","PARIS","2+2","4"
140 DATA "Largest planet","JUPITER","Colour of the sky, usually","BLUE",END
