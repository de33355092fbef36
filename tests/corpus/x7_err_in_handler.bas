10 REM an error inside the handler
20 ON ERROR GOTO 100
30 PRINT "start"
40 X=1/0
50 PRINT "after"
60 END
100 PRINT "handler: err";ERR;"at";ERL
110 Y=SQR(-4)
120 RESUME NEXT
