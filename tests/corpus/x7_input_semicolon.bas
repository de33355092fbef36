10 REM INPUT; keeps the cursor on the line
20 INPUT;"First";A$
30 PRINT " <- that was first"
40 INPUT "Second";B$
50 INPUT;C
60 PRINT "|";C
