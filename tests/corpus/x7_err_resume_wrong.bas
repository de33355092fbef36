10 REM RESUME without an error
20 PRINT "start"
30 RESUME NEXT
40 PRINT "never"
