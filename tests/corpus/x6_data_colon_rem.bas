10 READ A$,B$: PRINT A$;"|";B$
20 READ C$: PRINT C$
30 DATA abc:REM this is not data
40 DATA "x:y"
50 READ D$: PRINT D$
60 DATA last' comment?
