10 READ A$: PRINT "[";A$;"]"
20 READ B$: PRINT "[";B$;"]"
30 READ C$: PRINT "[";C$;"]"
40 DATA x,,y
