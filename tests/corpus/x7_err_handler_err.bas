10 REM an error inside the handler stops the program
20 ON ERROR GOTO 100
30 Z=0
40 PRINT "start"
50 X=1/Z
60 PRINT "after"
70 END
100 PRINT "handler: err";ERR;"at";ERL
110 Y=SQR(Z-4)
120 RESUME NEXT
