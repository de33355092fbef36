10 REM GET, INPUT# part of a record, then LINE INPUT# the rest
20 OPEN "R",#1,"GI.DAT",40
30 FIELD #1,40 AS R$
40 LSET R$="": PRINT #1,"12,tail of the line": PRINT #1,"second": PUT #1,1
50 GET #1,1
60 INPUT #1,N: LINE INPUT #1,T$: LINE INPUT #1,U$
70 PRINT N;"[";T$;"][";U$;"]"
80 CLOSE
