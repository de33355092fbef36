10 REM right-aligned numbers in a random file with RSET and STR$, read with VAL
20 OPEN "R",#1,"RC.DAT",20
30 FIELD #1,10 AS N$,10 AS V$
40 FOR I=1 TO 4
50 READ A$,X
60 LSET N$=A$:RSET V$=STR$(X)
70 PUT #1,I
80 NEXT
90 DATA pens,1.5,paper,12.25,ink,-3,desk,1000000
100 T=0
110 FOR I=1 TO 4:GET #1,I:PRINT N$;"|";V$;"|":T=T+VAL(V$):NEXT
120 PRINT "total";T
130 CLOSE:KILL "RC.DAT"
