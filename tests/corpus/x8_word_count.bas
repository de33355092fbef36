10 REM count words and lines of a text file
20 OPEN "O",#1,"T.TXT"
30 PRINT #1,"It was the best of times,"
40 PRINT #1,"  it was the worst   of times;"
50 PRINT #1,""
60 PRINT #1,"the end."
70 CLOSE
80 OPEN "I",#1,"T.TXT"
90 W=0:L=0:C=0
100 WHILE NOT EOF(1)
110 LINE INPUT #1,A$:L=L+1:C=C+LEN(A$)
120 INW=0
130 FOR I=1 TO LEN(A$)
140 B$=MID$(A$,I,1)
150 IF B$<>" " AND INW=0 THEN W=W+1:INW=1
160 IF B$=" " THEN INW=0
170 NEXT
180 WEND
190 CLOSE
200 PRINT L;"lines";W;"words";C;"chars"
210 KILL "T.TXT"
