10 REM a shopping list menu with string answers
20 DIM L$(10): N=0
30 PRINT "add/del/list/end";
40 INPUT C$
50 IF C$="add" THEN INPUT "item";L$(N+1): N=N+1: GOTO 30
60 IF C$="del" THEN IF N>0 THEN PRINT "removed ";L$(N): N=N-1: GOTO 30 ELSE PRINT "empty": GOTO 30
70 IF C$="list" THEN FOR I=1 TO N: PRINT I;L$(I): NEXT: GOTO 30
80 IF C$="end" THEN PRINT N;"items": END
90 PRINT "unknown: ";C$: GOTO 30
