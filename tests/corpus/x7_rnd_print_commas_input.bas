10 REM PRINT# with explicit commas, INPUT# of numbers and strings
20 OPEN "R",#1,"PC.DAT",32
30 FIELD #1,32 AS R$
40 LSET R$="": PRINT #1,"ab";",";12;",";"cd"
50 PUT #1,1: GET #1,1
60 INPUT #1,A$,N,B$
70 PRINT "[";A$;"]";N;"[";B$;"]"
80 LSET R$="": PRINT #1,"7,8,9": PUT #1,2: GET #1,2
90 INPUT #1,X,Y,Z: PRINT X;Y;Z
100 CLOSE
