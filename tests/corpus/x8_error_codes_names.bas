10 REM a table of error codes a program might raise, and their messages when untrapped
20 ON ERROR GOTO 100
30 FOR C=1 TO 30
40 ERROR C
50 NEXT
60 ON ERROR GOTO 0
70 ERROR 71
80 END
100 N=N+1:IF ERR<>C THEN PRINT "mismatch";ERR;C
110 RESUME NEXT
