10 REM LIFE ON A 10 BY 10 TORUS, 2 GENERATIONS
20 DIM G%(9, 9), H%(9, 9)
30 G%(1, 2) = 1: G%(2, 3) = 1: G%(3, 1) = 1: G%(3, 2) = 1: G%(3, 3) = 1
40 FOR N = 0 TO 1
50 PRINT "GEN"; N
60 FOR Y = 0 TO 9: L$ = ""
70 FOR X = 0 TO 9: L$ = L$ + MID$(".#", G%(X, Y) + 1, 1): NEXT X
80 PRINT L$: NEXT Y
90 FOR Y = 0 TO 9: FOR X = 0 TO 9: S% = 0
100 FOR DY = -1 TO 1: FOR DX = -1 TO 1
110 IF DX OR DY THEN S% = S% + G%((X + DX + 10) MOD 10, (Y + DY + 10) MOD 10)
120 NEXT DX, DY
130 H%(X, Y) = -(S% = 3 OR (S% = 2 AND G%(X, Y) = 1))
140 NEXT X, Y
150 FOR Y = 0 TO 9: FOR X = 0 TO 9: G%(X, Y) = H%(X, Y): NEXT X, Y
160 NEXT N
