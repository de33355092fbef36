10 OPEN "R",#1,"L.DAT",10
20 FIELD #1,4 AS A$,6 AS B$
30 LSET A$="abcdefgh": RSET B$="xy"
40 PRINT "[";A$;"][";B$;"]"
50 RSET A$="123456": LSET B$=""
60 PRINT "[";A$;"][";B$;"]"
70 A$="plain"
80 PRINT "[";A$;"]";LEN(A$)
90 PUT #1,1: GET #1,1: PRINT "[";B$;"]"
100 CLOSE
