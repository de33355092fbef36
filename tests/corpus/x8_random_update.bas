10 REM a random file of scores updated in place, records out of order
20 OPEN "R",#1,"SC.DAT",12
30 FIELD #1,10 AS N$,2 AS S$
40 FOR I=1 TO 3:READ R,NM$,SC
50 LSET N$=NM$:LSET S$=MKI$(SC):PUT #1,R
60 NEXT
70 DATA 3,Carol,70,1,Alan,55,5,Eve,90
80 PRINT "LOF";LOF(1)
90 FOR R=1 TO 5
100 GET #1,R
110 PRINT R;"[";N$;"]";
120 IF LEFT$(N$,1)=CHR$(0) OR N$=SPACE$(10) THEN PRINT " empty" ELSE PRINT CVI(S$)
130 NEXT
140 GET #1,1:LSET S$=MKI$(CVI(S$)+10):PUT #1
150 GET #1,1:PRINT "Alan now";CVI(S$);"LOC";LOC(1)
160 GET #1:PRINT "next is [";N$;"] LOC";LOC(1)
170 CLOSE:KILL "SC.DAT"
