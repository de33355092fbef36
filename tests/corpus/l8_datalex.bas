10 READ A$, B$, C, D$
20 PRINT "["; A$; "]["; B$; "]"; C; "["; D$; "]"
30 DATA   spaced out  , "quoted  " , 5 ,
40 READ E$: PRINT "["; E$; "]"
50 DATA "A":REM NOT DATA
60 READ F: PRINT F
70 DATA 1E2, &H10
80 READ G: PRINT G
