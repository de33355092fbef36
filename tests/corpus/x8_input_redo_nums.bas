10 REM typing letters where numbers go: ?Redo from start
20 INPUT "Width and height";W,H
30 PRINT "area";W*H
40 INPUT "Count";N%
50 PRINT "count";N%
60 INPUT "Three values";A,B,C
70 PRINT A;B;C
