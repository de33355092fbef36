10 REM inventory records printed with PRINT# USING into a random file
20 OPEN "R",#1,"IV.DAT",30
30 FIELD #1,12 AS N$,18 AS REST$
40 FOR I=1 TO 4: READ A$,Q,P
50 LSET N$=A$: LSET REST$=""
60 PRINT #1,A$;TAB(13);: PRINT #1,USING "### ##.##";Q;P
70 PUT #1,I: NEXT
80 DATA Bolts,100,.05,Nuts,250,.03,Hinges,12,1.75,Locks,3,12.5
90 FOR I=1 TO 4: GET #1,I: PRINT "[";N$;"|";LEFT$(REST$,9);"]": NEXT
100 CLOSE
