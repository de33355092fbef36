10 REM INPUT with too many and too few answers
20 INPUT "Three numbers";A,B,C
30 PRINT A;B;C
40 INPUT "One word";W$
50 PRINT "[";W$;"]"
60 INPUT "Two";X,Y: PRINT X;Y
