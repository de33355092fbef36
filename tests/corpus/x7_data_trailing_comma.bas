10 REM a DATA line ending in a comma and a quoted comma
20 READ A$,B$,C$,D$
30 PRINT "[";A$;"][";B$;"][";C$;"][";D$;"]"
40 DATA one,two,
50 DATA ",",end
