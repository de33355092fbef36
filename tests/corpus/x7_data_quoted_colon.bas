10 REM DATA with colons, quotes and REM
20 READ A$,B$: PRINT A$;"|";B$
30 READ C$: PRINT C$: REM after read
40 DATA "a:b",c
50 DATA "done" : REM comment here
60 READ D$: PRINT D$
70 DATA x'y
