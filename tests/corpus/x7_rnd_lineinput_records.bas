10 REM LINE INPUT# of records written with PRINT#, some too long
20 ON ERROR GOTO 200
30 OPEN "R",#1,"LR.DAT",16
40 FIELD #1,16 AS R$
50 FOR I=1 TO 3: READ T$: LSET R$="": PRINT #1,T$;: IF LEN(T$)<14 THEN PRINT #1,
60 PUT #1,I: NEXT
70 DATA "short","exactly 14 chr","much too long for it"
80 FOR I=1 TO 3: GET #1,I: LINE INPUT #1,L$: PRINT I;"[";L$;"]": NEXT
90 CLOSE: END
200 PRINT "error";ERR;"line";ERL: RESUME NEXT
