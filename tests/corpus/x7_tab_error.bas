10 REM TAB of a negative number
20 PRINT "before"
30 PRINT TAB(-1);"x"
40 PRINT "after"
