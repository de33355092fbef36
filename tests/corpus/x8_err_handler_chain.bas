10 REM ERROR raised in a handler goes to the default report
20 ON ERROR GOTO 100
30 PRINT "step 1"
40 ERROR 210
50 PRINT "step 3"
60 END
100 PRINT "handler sees";ERR;"from";ERL
110 IF ERR=210 THEN ERROR 211
120 RESUME NEXT
