10 REM one INPUT with five variables, answered in pieces
20 INPUT "Five numbers";A,B,C,D,E
30 PRINT A;B;C;D;E;"sum";A+B+C+D+E
40 INPUT "Two strings";S$,T$
50 PRINT "[";S$;"][";T$;"]"
