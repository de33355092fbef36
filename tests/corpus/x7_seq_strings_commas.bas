10 REM strings with commas and quotes through a sequential file
20 OPEN "O",#1,"STR.TXT"
30 PRINT #1,"plain"
40 PRINT #1,"with, comma"
50 WRITE #1,"with, comma"
60 WRITE #1,"say ""hi"""
70 PRINT #1,"  spaces  "
80 PRINT #1,""
90 PRINT #1,"last"
100 CLOSE
110 OPEN "I",#1,"STR.TXT"
120 FOR I=1 TO 9
130 IF EOF(1) THEN PRINT "EOF at";I: GOTO 160
140 INPUT #1,A$: PRINT I;"[";A$;"]"
150 NEXT
160 CLOSE
