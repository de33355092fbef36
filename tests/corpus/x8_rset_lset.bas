10 REM LSET and RSET of short, exact and long strings into fields
20 OPEN "R",#1,"F.DAT",24
30 FIELD #1,8 AS A$,8 AS B$,8 AS C$
40 FOR I=1 TO 4
50 READ X$
60 LSET A$=X$:RSET B$=X$:LSET C$=LEFT$(X$,3)
70 PUT #1,I
80 NEXT
90 DATA AB,EXACTLY8,"much too long text",""
100 FOR I=1 TO 4
110 GET #1,I
120 PRINT "|";A$;"|";B$;"|";C$;"|";LEN(A$)
130 NEXT
140 CLOSE
150 KILL "F.DAT"
