10 REM a log of fixed records made with PRINT# and read with LINE INPUT#
20 OPEN "R",#1,"LOG.DAT",32
30 FIELD #1,32 AS R$
40 FOR I=1 TO 4
50 LSET R$=""
60 PRINT #1,USING "Entry ## at ###.# deg";I;I*22.5
70 PUT #1,I
80 NEXT
90 FOR I=1 TO 4
100 GET #1,I: LINE INPUT #1,L$
110 PRINT LEN(L$);"[";L$;"]"
120 NEXT
130 CLOSE
