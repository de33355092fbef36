10 REM TAB beyond WIDTH and TAB to the current column
20 WIDTH 40
30 PRINT "abc";TAB(45);"d"
40 PRINT "abc";TAB(4);"d"
50 PRINT "abc";TAB(3);"d"
60 PRINT TAB(40);"e"
70 PRINT TAB(41);"f"
80 PRINT SPC(39);"g";"h"
90 PRINT SPC(45);"i"
100 WIDTH 80
110 PRINT "done"
