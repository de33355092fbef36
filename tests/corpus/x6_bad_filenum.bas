10 OPEN "O",#1,"X.TXT"
20 PRINT #1,"ok"
30 CLOSE #1
40 PRINT "closed"
50 PRINT #1,"after close"
