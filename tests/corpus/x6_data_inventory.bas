10 REM stock report from DATA
20 READ N
30 DIM I$(N),Q(N),P(N)
40 FOR K=1 TO N: READ I$(K),Q(K),P(K): NEXT
50 RESTORE 120
60 READ T$: PRINT T$
70 FOR K=1 TO N
80 PRINT USING "\          \###  @ $##.##";I$(K);Q(K);P(K)
90 NEXT
100 DATA 4
110 DATA hammer,3,12.95,"saw, hand",1,22.5,nails,500,.02,glue,0,3
120 DATA "== STOCK =="
