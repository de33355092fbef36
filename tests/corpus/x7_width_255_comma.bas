10 REM commas far out on a line at WIDTH 255 and at WIDTH 200
20 WIDTH 255
30 PRINT STRING$(230,"a"),"b",
40 PRINT "c",
50 PRINT "d"
60 WIDTH 200
70 PRINT STRING$(180,"e"),"f",
80 PRINT "g"
90 WIDTH 13: PRINT "h","i"
