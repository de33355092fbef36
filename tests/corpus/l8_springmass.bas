10 REM SPRING MASS DAMPER BY EULER STEPS
20 M = 2: K = 50: C = 1.5: DT = .01
30 X = .1: V = 0: T = 0
40 PRINT "   T        X          V"
50 FOR S = 1 TO 200
60 A = (-K * X - C * V) / M
70 V = V + A * DT: X = X + V * DT: T = T + DT
80 IF S MOD 20 = 0 THEN PRINT USING "##.##  +#.######  +##.#####"; T, X, V
90 NEXT S
100 W = SQR(K / M): Z = C / (2 * SQR(K * M))
110 PRINT "OMEGA"; W; "ZETA"; Z; "PERIOD"; 2 * 3.14159 / (W * SQR(1 - Z * Z))
