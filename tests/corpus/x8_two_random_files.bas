10 REM two random files open at once, copying records between them
20 OPEN "R",#1,"R1.DAT",8:FIELD #1,8 AS A$
30 OPEN "R",#2,"R2.DAT",16:FIELD #2,8 AS B$,8 AS C$
40 FOR I=1 TO 3:LSET A$="src"+STR$(I):PUT #1,I:NEXT
50 FOR I=3 TO 1 STEP -1
60 GET #1,I
70 LSET B$=A$:RSET C$=STR$(I*I)
80 PUT #2,4-I
90 NEXT
100 FOR I=1 TO 3:GET #2,I:PRINT "[";B$;"|";C$;"]":NEXT
110 PRINT LOF(1);LOF(2)
120 CLOSE #1,#2
130 KILL "R1.DAT":KILL "R2.DAT"
