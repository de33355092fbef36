10 REM LEAST SQUARES LINE FIT
20 N = 0: SX = 0: SY = 0: SXY = 0: SXX = 0
30 READ X, Y: IF X < 0 THEN 70
40 N = N + 1: SX = SX + X: SY = SY + Y
50 SXY = SXY + X * Y: SXX = SXX + X * X
60 GOTO 30
70 B = (N * SXY - SX * SY) / (N * SXX - SX * SX)
80 A = (SY - B * SX) / N
90 PRINT "Y ="; A; "+"; B; "* X"
100 RESTORE: R = 0
110 READ X, Y: IF X < 0 THEN PRINT "RESIDUAL SS"; R: END
120 E = Y - (A + B * X): R = R + E * E
130 PRINT X, Y, A + B * X, E
140 GOTO 110
150 DATA 1,2.1,2,3.9,3,6.2,4,7.8,5,10.1,6,12.2,-1,0
