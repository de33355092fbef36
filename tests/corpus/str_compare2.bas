10 A$="ABC": B$="ABC ": C$="abc"
20 PRINT A$=B$;A$<B$;A$<C$;""<A$
30 PRINT A$+B$+C$
40 PRINT LEN(A$+B$)
50 IF A$ THEN PRINT "X"
