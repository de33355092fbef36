10 REM checkbook: append records at LOF/reclen+1, then a running balance
20 OPEN "R",#1,"CHK.DAT",24
30 FIELD #1,2 AS K$,18 AS M$,4 AS A$
40 FOR I=1 TO 5
50 READ NO%,MEMO$,AMT!
60 R=LOF(1)/24+1
70 LSET K$=MKI$(NO%):LSET M$=MEMO$:LSET A$=MKS$(AMT!)
80 PUT #1,R
90 NEXT
100 DATA 0,Deposit,500,101,Groceries,-82.17,102,Electric,-45.5
110 DATA 0,Refund,12.03,103,Rent for the month of May,-400
120 B=0
130 FOR R=1 TO LOF(1)/24
140 GET #1,R
150 B=B+CVS(A$)
160 PRINT USING "### \                \ #####.## #####.##";CVI(K$);M$;CVS(A$);B
170 NEXT
180 CLOSE:KILL "CHK.DAT"
