10 REM INPUT# of a quoted string that fills its record
20 ON ERROR GOTO 200
30 OPEN "R",#1,"QE.DAT",12
40 FIELD #1,12 AS R$
50 LSET R$=CHR$(34)+"abc"+CHR$(34)+",5"
60 INPUT #1,A$,N: PRINT "[";A$;"]";N
70 GET #1,1
80 LSET R$=CHR$(34)+"abcdefghijk"
90 INPUT #1,B$: PRINT "[";B$;"]"
100 CLOSE: END
200 PRINT "error";ERR;"line";ERL: RESUME NEXT
