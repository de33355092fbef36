10 REM PAYROLL WITH TAX BRACKETS
20 PRINT "NAME      HOURS   RATE    GROSS     TAX      NET"
30 READ N$, H, R: IF N$ = "*" THEN 120
40 G = H * R: IF H > 40 THEN G = G + (H - 40) * R * .5
50 T = 0
60 IF G > 500 THEN T = (G - 500) * .3 + 60: GOTO 90
70 IF G > 200 THEN T = (G - 200) * .2: GOTO 90
80 T = 0
90 PRINT USING "\       \ ###.#  ##.##  #####.##  ####.##  #####.##"; N$, H, R, G, T, G - T
100 TG = TG + G: TT = TT + T
110 GOTO 30
120 PRINT USING "TOTALS              $$#####.## $$####.##"; TG, TT
130 DATA SMITH,40,12.5,JONES,45.5,20,"O'HARA",10,8.75,VERYLONGNAMEHERE,60,33.3,*,0,0
