10 REM checkbook register kept in a file
20 OPEN "O",#1,"CHECKS.TXT"
30 READ D$,A: IF D$="END" THEN 60
40 WRITE #1,D$,A: GOTO 30
60 CLOSE
70 DATA "Deposit",500,"Rent",-350.00,"Food",-72.45,"Refund",12.5,"Fee",-2,END,0
80 OPEN "I",#1,"CHECKS.TXT": B=0
90 PRINT "Description       Amount    Balance"
100 IF EOF(1) THEN 140
110 INPUT #1,D$,A: B=B+A
120 PRINT USING "\              \ ####.##- #####.##";D$;A;B
130 GOTO 100
140 CLOSE: PRINT USING "Final balance  $$#####.##";B
