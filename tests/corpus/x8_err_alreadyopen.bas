10 REM File already open: the same number twice, the same file twice
20 ON ERROR GOTO 200
30 OPEN "O",#1,"AO.DAT"
40 OPEN "O",#1,"OTHER.DAT"
50 OPEN "I",#2,"AO.DAT"
60 OPEN "O",#2,"AO.DAT"
70 PRINT #1,"x"
80 CLOSE
90 KILL "AO.DAT"
100 OPEN "I",#1,"OTHER.DAT"
110 PRINT "end"
120 END
200 PRINT "line";ERL;":";ERR
210 RESUME NEXT
