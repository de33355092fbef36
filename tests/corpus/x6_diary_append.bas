10 REM diary: count entries, show the last one
20 OPEN "O",#1,"DIARY.TXT"
30 FOR D=1 TO 3
40 READ E$
50 PRINT #1,"Day";D;": ";E$
60 NEXT
70 CLOSE
80 OPEN "I",#1,"DIARY.TXT"
90 N=0
100 IF EOF(1) THEN 130
110 LINE INPUT #1,L$: N=N+1
120 GOTO 100
130 CLOSE
140 PRINT N;"entries; last: ";L$
150 DATA "Rain, all day","Sun","Wind; cold"
