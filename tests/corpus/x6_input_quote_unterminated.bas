10 INPUT A$,B$
20 PRINT "[";A$;"][";B$;"]"
30 INPUT C$
40 PRINT "[";C$;"]"
