10 REM two FIELD statements over the same buffer
20 OPEN "R",#1,"FR.DAT",12
30 FIELD #1,12 AS W$
40 FIELD #1,4 AS A$,4 AS B$,4 AS C$
50 LSET W$="ABCDEFGHIJKL"
60 PRINT A$;"|";B$;"|";C$
70 RSET B$="z": PUT #1,1
80 GET #1,1: PRINT W$;LEN(W$)
90 CLOSE
