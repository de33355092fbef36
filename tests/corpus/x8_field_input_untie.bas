10 REM INPUT # and READ into a FIELD variable leave the buffer too
20 OPEN "O",#2,"SRC.DAT":PRINT #2,"from file":CLOSE #2
30 OPEN "R",#1,"FU.DAT",12
40 FIELD #1,6 AS A$,6 AS B$
50 LSET A$="first":LSET B$="second":PUT #1,1
60 READ A$
70 OPEN "I",#2,"SRC.DAT":INPUT #2,B$:CLOSE #2
80 PRINT "[";A$;"][";B$;"]"
90 LSET A$="x":LSET B$="y":PUT #1,2
100 GET #1,1:PRINT "after GET: [";A$;"][";B$;"]"
110 FIELD #1,6 AS A$,6 AS B$
120 GET #1,2:PRINT "refielded: [";A$;"][";B$;"]"
130 CLOSE:KILL "FU.DAT":KILL "SRC.DAT"
140 DATA "from data"
