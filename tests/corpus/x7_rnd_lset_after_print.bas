10 REM LSET after PRINT# keeps the PRINT#'s position
20 OPEN "R",#1,"LA.DAT",20
30 FIELD #1,20 AS R$
40 LSET R$="-"
50 PRINT #1,"abc";
60 LSET R$="...................."
70 PRINT #1,"def";
80 PRINT "[";R$;"]"
90 CLOSE
