10 OPEN "R",#1,"RS.DAT",8
20 FIELD #1,8 AS F$
30 LSET F$="abc"
40 G$=F$
50 LSET F$="xyz"
60 PRINT "[";G$;"][";F$;"]"
70 H$=F$+"!"
80 PRINT H$;LEN(F$)
90 MID$(F$,2,1)="Q"
100 PRINT "[";F$;"]"
110 CLOSE
