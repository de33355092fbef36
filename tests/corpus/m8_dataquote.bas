10 REM DATA WITH QUOTES, SPACES AND EMPTY ITEMS
20 FOR I=1 TO 7
30 READ A$
40 PRINT I;"[";A$;"]";LEN(A$)
50 NEXT I
60 DATA  spaced out  ,"  kept  ",,"A,B",last one
70 DATA "",plain
