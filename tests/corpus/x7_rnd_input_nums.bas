10 REM numbers PRINTed into records, INPUT# back with their sum
20 OPEN "R",#1,"NU.DAT",40
30 FIELD #1,40 AS R$
40 FOR I=1 TO 3: LSET R$="": PRINT #1,I;I*I,I^3: PUT #1,I: NEXT
50 T=0
60 FOR I=1 TO 3: GET #1,I: INPUT #1,A,B,C: PRINT A;B;C: T=T+A+B+C: NEXT
70 PRINT "total";T
80 CLOSE
