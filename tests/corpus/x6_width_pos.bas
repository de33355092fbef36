10 WIDTH 20
20 PRINT "This line is quite a bit longer than twenty columns wide"
30 FOR I=1 TO 12: PRINT I;: NEXT: PRINT
40 PRINT "A";TAB(15);"B";TAB(25);"C"
50 PRINT "pos";POS(0)
60 PRINT "ab","cd","ef","gh"
70 WIDTH 255
80 PRINT STRING$(100,"x")
90 PRINT STRING$(300,"y")
100 WIDTH 80
110 PRINT STRING$(85,"z")
