10 REM a string where READ wants a number
20 READ A,B
30 PRINT A;B
40 DATA 5,abc
