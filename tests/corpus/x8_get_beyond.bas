10 REM GET past the end of a random file, PUT far beyond it
20 OPEN "R",#1,"GB.DAT",16
30 FIELD #1,4 AS A$,12 AS B$
40 LSET A$=MKS$(3.5):LSET B$="first":PUT #1,1
50 GET #1,5
60 PRINT "rec 5: [";B$;"]";LEN(B$);ASC(A$)
70 LSET A$=MKS$(-1):LSET B$="tenth":PUT #1,10
80 PRINT "LOF";LOF(1)
90 GET #1,7:PRINT "rec 7:";ASC(B$)
100 GET #1,10:PRINT CVS(A$);B$
110 GET #1,1:PRINT CVS(A$);B$
120 CLOSE:KILL "GB.DAT"
