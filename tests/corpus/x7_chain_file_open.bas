10 REM a file open across CHAIN
20 OPEN "O",#1,"CH.TXT"
30 PRINT #1,"written before chain"
40 CLOSE #1
50 COMMON N$
60 N$="CH.TXT"
70 PRINT "chaining"
80 CHAIN "PART2"
