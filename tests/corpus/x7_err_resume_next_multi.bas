10 REM RESUME NEXT in the middle of a multi-statement line
20 ON ERROR GOTO 100
30 Z=0: PRINT "a";: X=1/Z: PRINT "b";: Y=LOG(Z): PRINT "c"
40 PRINT "next line"
50 END
100 PRINT "<";ERR;">";: RESUME NEXT
