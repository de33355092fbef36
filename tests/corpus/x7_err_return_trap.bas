10 REM RETURN without GOSUB, NEXT without FOR, trapped
20 ON ERROR GOTO 100
30 RETURN
40 PRINT "after return"
50 NEXT
60 PRINT "after next"
70 END
100 PRINT "error";ERR;"line";ERL: RESUME NEXT
