10 REM spaces around typed numbers and inside them
20 FOR I=1 TO 5
30 INPUT "N";X
40 PRINT "[";X;"]"
50 NEXT
