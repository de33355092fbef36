10 REM FIELD overflow trapped while filling records
20 ON ERROR GOTO 200
30 OPEN "R",#1,"FT.DAT",10
40 FIELD #1,10 AS R$
50 FOR I=1 TO 3
60 READ T$: LSET R$=""
70 PRINT #1,T$
80 PUT #1,I
90 NEXT
100 FOR I=1 TO 3: GET #1,I: PRINT "[";R$;"]": NEXT
110 CLOSE: END
200 PRINT "too long:";T$;" err";ERR: RESUME 80
210 DATA short,"exactly8","this is far too long"
