10 REM TOWERS OF HANOI WITH AN EXPLICIT STACK
20 DIM N(20), F(20), T(20), U(20), S(20)
30 P = 1: N(1) = 4: F(1) = 1: T(1) = 3: U(1) = 2: S(1) = 0: M = 0
40 IF P = 0 THEN PRINT "MOVES:"; M: END
50 IF N(P) = 0 THEN P = P - 1: GOTO 40
60 ON S(P) + 1 GOTO 70, 90, 110
70 S(P) = 1: P = P + 1: N(P) = N(P - 1) - 1: F(P) = F(P - 1): T(P) = U(P - 1): U(P) = T(P - 1): S(P) = 0: GOTO 40
90 M = M + 1: PRINT F(P); "->"; T(P); : IF M MOD 5 = 0 THEN PRINT
100 S(P) = 2: P = P + 1: N(P) = N(P - 1) - 1: F(P) = U(P - 1): T(P) = T(P - 1): U(P) = F(P - 1): S(P) = 0: GOTO 40
110 P = P - 1: GOTO 40
