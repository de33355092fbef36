10 REM commas, TAB and SPC in a random buffer
20 OPEN "R",#1,"PZ.DAT",60
30 FIELD #1,60 AS R$
40 LSET R$=""
50 PRINT #1,"a","b";TAB(20);"c";SPC(3);"d";
60 PRINT "[";R$;"]"
70 LSET R$="": PUT #1,1
80 PRINT #1,1,2,3,4;
90 PRINT "[";R$;"]"
100 LSET R$="": GET #1,1
110 PRINT #1,"x";: PRINT #1,TAB(5);"y";
120 PRINT "[";R$;"]"
130 CLOSE
