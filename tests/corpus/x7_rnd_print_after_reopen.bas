10 REM the PRINT# position after CLOSE and OPEN again
20 OPEN "R",#1,"RO.DAT",20
30 FIELD #1,20 AS R$
40 LSET R$="": PRINT #1,"first";: PUT #1,1
50 PRINT #1,"abc";
60 CLOSE
70 OPEN "R",#1,"RO.DAT",20
80 FIELD #1,20 AS R$
90 PRINT #1,"xy";
100 PRINT "[";R$;"]"
110 GET #1,1: PRINT "[";R$;"]"
120 CLOSE
