10 REM checkbook register in a sequential file
20 OPEN "O",#1,"CHECKS.DAT"
30 FOR I=1 TO 5: READ N%,P$,A: WRITE #1,N%,P$,A: NEXT
40 CLOSE #1
50 OPEN "I",#1,"CHECKS.DAT"
60 B=500
70 PRINT "No.  Payee              Amount   Balance"
80 IF EOF(1) THEN 130
90 INPUT #1,N%,P$,A
100 B=B-A
110 PRINT USING "#### \                \ ####.## #####.##";N%;P$;A;B
120 GOTO 80
130 CLOSE #1
140 IF B<0 THEN PRINT USING "Overdrawn by $$###.##";-B ELSE PRINT "OK"
150 DATA 101,"Gas & Electric",45.67,102,"Grocer, Main St.",123.4
160 DATA 103,Rent,300,104,"Dr. ""Bones""",75,105,Cash,0.5
