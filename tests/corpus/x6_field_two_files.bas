10 OPEN "R",#1,"F1.DAT",10: OPEN "R",#2,"F2.DAT",10
20 FIELD #1,10 AS A$: FIELD #2,10 AS B$
30 LSET A$="first": LSET B$="second"
40 PUT #1,1: PUT #2,1
50 LSET A$=B$
60 PRINT "[";A$;"][";B$;"]"
70 GET #1,1: GET #2,1
80 PRINT "[";A$;"][";B$;"]"
90 CLOSE: PRINT "[";A$;"]"
