10 READ A$: PRINT "[";A$;"]"
20 READ B$: PRINT B$
30 DATA "x"  ,z
