10 REM ?Redo from start under a narrow WIDTH
20 WIDTH 20
30 INPUT "A number please";N
40 PRINT "N=";N
50 INPUT "Two more";A,B
60 PRINT A;B
