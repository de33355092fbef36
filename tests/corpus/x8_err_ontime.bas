10 REM an error handler set late, then changed
20 PRINT "no handler yet"
30 ON ERROR GOTO 100
40 X=SQR(-4)
50 ON ERROR GOTO 150
60 Y=ASC("")
70 ON ERROR GOTO 0
80 PRINT "done":END
100 PRINT "first handler";ERR:RESUME NEXT
150 PRINT "second handler";ERR:RESUME NEXT
