10 REM CHAIN: does the file stay open in the chained program?
20 COMMON K
30 K=42
40 OPEN "O",#1,"CK.DAT":PRINT #1,"line one"
50 CHAIN "NEXTP"
