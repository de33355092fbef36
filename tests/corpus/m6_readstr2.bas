10 READ A$,B$,C$,D$: PRINT "[";A$;"][";B$;"][";C$;"][";D$;"]"
20 READ N,M
30 PRINT N;M
40 READ Z
40 DATA X,  SPACED  ,"Q,",
50 DATA 1,,ABC
