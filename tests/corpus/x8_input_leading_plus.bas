10 REM typed numbers with signs, exponents and extra dots
20 DATA 1
30 FOR I=1 TO 7
40 INPUT X
50 PRINT X
60 NEXT
