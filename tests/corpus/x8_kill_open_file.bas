10 REM KILL of a file that is open is refused (File already open)
20 ON ERROR GOTO 100
30 OPEN "O",#1,"KO.DAT":PRINT #1,"data"
40 KILL "KO.DAT"
50 CLOSE #1
60 KILL "KO.DAT"
70 KILL "KO.DAT"
80 PRINT "end"
90 END
100 PRINT "ERR";ERR;"line";ERL
110 RESUME NEXT
