10 REM a sales table printed with one PRINT USING format reused
20 F$="\      \#####.## #####.## ####.#%"
30 PRINT "REGION     LAST YR   THIS YR  CHANGE"
40 FOR I=1 TO 5
50 READ R$,A,B
60 C=(B-A)/A*100
70 PRINT USING F$;R$;A;B;C
80 TA=TA+A:TB=TB+B
90 NEXT
100 DATA North,1000,1250.5,South,2500,2100,East,333.33,333.33,West,10,99999,Central,50000,1
110 PRINT USING F$;"TOTAL";TA;TB;(TB-TA)/TA*100
