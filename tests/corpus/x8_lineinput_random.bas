10 REM LINE INPUT # and INPUT # from a random file's buffer after GET
20 OPEN "R",#1,"LR.DAT",32
30 FIELD #1,32 AS R$
40 LSET R$="alpha,beta"+CHR$(13)+CHR$(10)+"12 34":PUT #1,1
50 GET #1,1
60 LINE INPUT #1,A$:PRINT "[";A$;"]"
70 INPUT #1,X,Y:PRINT X;Y
80 GET #1,1
90 INPUT #1,P$,Q$:PRINT "[";P$;"][";Q$;"]"
100 CLOSE:KILL "LR.DAT"
