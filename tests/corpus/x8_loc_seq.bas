10 REM LOC and LOF while writing and reading a sequential file
20 OPEN "O",#1,"L.DAT"
30 FOR I=1 TO 40
40 PRINT #1,"line number";I;"of the file"
50 IF I MOD 10=0 THEN PRINT "wrote";I;"LOC";LOC(1)
60 NEXT
70 CLOSE
80 OPEN "I",#1,"L.DAT"
90 PRINT "LOF";LOF(1)
100 N=0
110 WHILE NOT EOF(1)
120 LINE INPUT #1,A$:N=N+1
130 IF N MOD 13=0 THEN PRINT "read";N;"LOC";LOC(1)
140 WEND
150 PRINT "lines";N;"LOC";LOC(1)
160 CLOSE:KILL "L.DAT"
