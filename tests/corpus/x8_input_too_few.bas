10 REM too few items: ?? asks for the rest; too many: ?Extra ignored
20 INPUT "x,y,z";X,Y,Z
30 PRINT "sum";X+Y+Z
40 INPUT "a$,b$";A$,B$
50 PRINT A$;"/";B$
60 INPUT "one";O
70 PRINT O
80 INPUT "n,s";N,S$
90 PRINT N;S$
