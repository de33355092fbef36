10 REM RESUME without an error, and RETURN in a handler
20 ON ERROR GOTO 100
30 PRINT "before"
40 GOSUB 200
50 PRINT "after gosub"
60 RESUME NEXT
70 PRINT "end"
80 END
100 PRINT "trapped";ERR;"at";ERL
110 RESUME 70
200 PRINT "in sub"
210 X=1/0
220 PRINT "sub goes on"
230 RETURN
