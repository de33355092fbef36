10 REM CHAIN with a file still open
20 OPEN "O",#1,"LEFT.TXT"
30 PRINT #1,"line one"
40 CHAIN "NEXTP"
