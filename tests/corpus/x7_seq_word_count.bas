10 REM count words in a text file
20 OPEN "O",#1,"TEXT.TXT"
30 PRINT #1,"The cat sat on the mat."
40 PRINT #1,"  Two  spaces here "
50 PRINT #1,""
60 PRINT #1,"one"
70 CLOSE
80 OPEN "I",#1,"TEXT.TXT": W=0: L=0
90 WHILE NOT EOF(1)
100 LINE INPUT #1,A$: L=L+1: IN=0
110 FOR I=1 TO LEN(A$)
120 C$=MID$(A$,I,1)
130 IF C$<>" " AND IN=0 THEN W=W+1: IN=1
140 IF C$=" " THEN IN=0
150 NEXT I
160 WEND
170 CLOSE
180 PRINT L;"lines";W;"words"
