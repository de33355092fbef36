10 REM an INPUT prompt near the end of a WIDTH 24 line
20 WIDTH 24
30 PRINT "12345678901234567890";
40 INPUT "Q";A
50 PRINT "A=";A
60 PRINT STRING$(22,"x");
70 INPUT B$
80 PRINT B$
90 LINE INPUT "a long prompt that is past the width: ";C$
100 PRINT C$
