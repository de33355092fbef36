10 REM ERROR statement inside the handler (untrapped)
20 ON ERROR GOTO 100
30 PRINT "go"
40 ERROR 7
50 PRINT "not reached"
100 PRINT "handler for";ERR
110 ERROR 14
