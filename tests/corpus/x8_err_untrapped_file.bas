10 REM an untrapped Input past end in the middle of a report
20 OPEN "O",#1,"U.DAT"
30 WRITE #1,"alpha",1
40 WRITE #1,"beta",2
50 CLOSE
60 OPEN "I",#1,"U.DAT"
70 FOR I=1 TO 3
80 INPUT #1,A$,N
90 PRINT I;A$;N
100 NEXT
110 PRINT "not here"
