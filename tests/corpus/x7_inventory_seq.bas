10 REM inventory kept in a sequential file
20 OPEN "O",#1,"INV.TXT"
30 FOR I=1 TO 5: READ P$,Q,C: WRITE #1,P$,Q,C: NEXT
40 CLOSE #1
50 DATA "Hammer",12,9.95,"Saw",3,14.5,"Drill, cordless",1,89,"Nails",2000,.01,"Tape",0,3.25
60 OPEN "I",#1,"INV.TXT"
70 T=0
80 IF EOF(1) THEN 130
90 INPUT #1,P$,Q,C
100 PRINT USING "\              \ ##### $$###.## $$#####.##";P$;Q;C;Q*C
110 T=T+Q*C
120 GOTO 80
130 CLOSE #1
140 PRINT USING "Total value:                   $$#####.##";T
150 OPEN "A",#1,"INV.TXT": WRITE #1,"Glue",4,1.99: CLOSE
160 OPEN "I",#1,"INV.TXT": K=0
170 WHILE NOT EOF(1): LINE INPUT #1,L$: K=K+1: PRINT K;L$: WEND
180 CLOSE
