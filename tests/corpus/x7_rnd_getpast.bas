10 REM GET of a record not yet written
20 OPEN "R",#1,"GP.DAT",10
30 FIELD #1,10 AS R$
40 LSET R$="first": PUT #1,1
50 LSET R$="third": PUT #1,3
60 FOR I=1 TO 4: GET #1,I: PRINT I;"[";R$;"]";LOC(1): NEXT
70 PRINT "LOF";LOF(1)
80 CLOSE
