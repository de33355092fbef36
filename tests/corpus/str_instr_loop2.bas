10 S$="A,B,,C,"
20 P=1
30 Q=INSTR(P,S$,","): IF Q=0 THEN PRINT "[";MID$(S$,P);"]": END
40 PRINT "[";MID$(S$,P,Q-P);"]";: P=Q+1: GOTO 30
