10 INPUT A$
20 PRINT "[";A$;"]"
30 INPUT B$
40 PRINT "[";B$;"]"
50 INPUT C$,D$
60 PRINT "[";C$;"][";D$;"]"
