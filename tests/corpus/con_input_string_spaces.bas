10 INPUT A$
20 PRINT "[";A$;"]"
30 INPUT B$,C$
40 PRINT "[";B$;"][";C$;"]"
