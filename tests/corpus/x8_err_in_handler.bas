10 REM an error inside the error handler is not trapped
20 ON ERROR GOTO 100
30 PRINT "opening"
40 OPEN "I",#1,"MISSING.DAT"
50 PRINT "never"
60 END
100 PRINT "handler: ERR";ERR;"ERL";ERL
110 OPEN "I",#2,"ALSOGONE.DAT"
120 PRINT "after"
130 RESUME NEXT
