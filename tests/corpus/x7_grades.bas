10 REM grade book from DATA to a file and back
20 OPEN "O",#1,"GR.TXT"
30 FOR I=1 TO 5: READ N$,A,B,C: PRINT #1,N$;",";A;",";B;",";C: NEXT
40 CLOSE
50 DATA Ann,90,85,77,Bob,60,72,58,Cy,100,100,99,Dee,45,50,40,Eve,88,91,94
60 OPEN "I",#1,"GR.TXT"
70 PRINT "Name    Avg   Grade"
80 FOR I=1 TO 5
90 INPUT #1,N$,A,B,C
100 M=(A+B+C)/3
110 IF M>=90 THEN G$="A" ELSE IF M>=80 THEN G$="B" ELSE IF M>=70 THEN G$="C" ELSE IF M>=60 THEN G$="D" ELSE G$="F"
120 PRINT USING "\     \ ###.#  !";N$;M;G$
130 NEXT
140 CLOSE
