10 REM CHAIN with COMMON after writing a file
20 COMMON N,T$
30 N=3:T$="totals"
40 OPEN "O",#1,"CH.DAT"
50 FOR I=1 TO N:WRITE #1,I,I*10:NEXT
60 CLOSE #1
70 PRINT "chaining with";N;T$
80 CHAIN "PART2"
