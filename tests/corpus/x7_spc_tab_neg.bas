10 REM TAB and SPC of odd arguments
20 PRINT "a";TAB(0);"b"
30 PRINT "a";SPC(0);"b"
40 PRINT "abcdef";TAB(3);"g"
50 PRINT TAB(1.6);"h"
60 PRINT SPC(2.5);"i"
70 PRINT TAB(255);"j"
80 PRINT "k";SPC(255);"l"
