10 REM the column a random file's PRINT# keeps across PUT
20 OPEN "R",#1,"PC.DAT",40
30 FIELD #1,40 AS R$
40 LSET R$="": PRINT #1,"abc";: PUT #1,1
50 LSET R$="": PRINT #1,,"x";: PRINT "[";R$;"]"
60 PUT #1,1: LSET R$="": PRINT #1,"y",;: PRINT "[";R$;"]"
70 PUT #1,1: LSET R$="": PRINT #1,"1234567890123456789";: PUT #1,1
80 LSET R$="": PRINT #1,"z",;: PRINT "[";R$;"]"
90 PUT #1,1: LSET R$="": PRINT #1,"": PUT #1,1: LSET R$="": PRINT #1,"q",;: PRINT "[";R$;"]"
100 CLOSE
