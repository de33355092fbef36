10 REM write grades then average them
20 OPEN "O",#1,"GRADES.TXT"
30 FOR I=1 TO 5: READ N$,G: WRITE #1,N$,G: NEXT I
40 CLOSE #1
50 OPEN "I",#1,"GRADES.TXT"
60 T=0: C=0
70 IF EOF(1) THEN 110
80 INPUT #1,N$,G
90 PRINT USING "\        \ ###.#";N$;G
100 T=T+G: C=C+1: GOTO 70
110 CLOSE #1
120 PRINT USING "Average of # students: ###.##";C;T/C
130 DATA Ann,91.5,Bob,78,"Cy, Jr.",88.25,Dee,100,Ed,59.9
