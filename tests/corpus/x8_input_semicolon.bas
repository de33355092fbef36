10 REM INPUT; keeps the cursor on the line after the answer
20 INPUT;"First";A$
30 PRINT " <- first"
40 INPUT "Second";B$
50 PRINT "then";
60 INPUT;C
70 PRINT "=";C
80 INPUT "";D$
90 PRINT "got ";D$
100 INPUT "No question mark",E$
110 PRINT E$
