10 OPEN "R",#1,"F.DAT",20
20 FIELD #1,10 AS A$,8 AS B$
30 PRINT "ok so far"
40 FIELD #1,15 AS A$,6 AS B$
50 PRINT "not reached"
