10 REM class average from a file written by WRITE#
20 OPEN "O",#1,"CLASS.TXT"
30 FOR I=1 TO 5: READ N$,M: WRITE #1,N$,M: NEXT: CLOSE
40 DATA "Ann",78,"Ben",92.5,"Cy",61,"Dot",88,"Ed",49.5
50 OPEN "I",#1,"CLASS.TXT"
60 WHILE NOT EOF(1): INPUT #1,N$,M: S=S+M: K=K+1
70 IF M<50 THEN PRINT N$;" needs help"
80 WEND: CLOSE
90 PRINT USING "Average of # students: ###.##";K;S/K
