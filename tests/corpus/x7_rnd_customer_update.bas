10 REM customer balances: WRITE# records, update by INPUT# and WRITE# again
20 OPEN "R",#1,"CU.DAT",32
30 FIELD #1,32 AS R$
40 FOR I=1 TO 3: READ N$,B: WRITE #1,N$,B: PUT #1,I: NEXT
50 DATA "Acme Ltd",100.5,"Bell & Co",-20,"Cray",0
60 FOR I=1 TO 3
70 GET #1,I: INPUT #1,N$,B
80 B=B*1.05
90 WRITE #1,N$,B: PUT #1,I
100 NEXT
110 FOR I=1 TO 3: GET #1,I: INPUT #1,N$,B: PRINT USING "\        \ ####.##";N$;B: NEXT
120 CLOSE
