10 REM bank accounts: deposit to each record in place
20 OPEN "R",#1,"ACCT.DAT",14
30 FIELD #1,10 AS NM$,4 AS BL$
40 FOR I=1 TO 3: READ A$,B: LSET NM$=A$: LSET BL$=MKS$(B): PUT #1,I: NEXT
50 FOR I=1 TO 3
60 GET #1,I
70 B=CVS(BL$)*1.1+5
80 LSET BL$=MKS$(B)
90 PUT #1,I
100 NEXT
110 FOR I=1 TO 3: GET #1,I: PRINT USING "\        \ #####.##";NM$;CVS(BL$): NEXT
120 CLOSE
130 DATA Able,100,Baker,0,Charlie,-20.5
