10 INPUT "Three numbers";A,B,C
20 PRINT A+B+C
30 INPUT "Two strings";X$,Y$
40 PRINT "[";X$;"][";Y$;"]"
50 INPUT A%
60 PRINT A%
70 INPUT "Again";D
80 PRINT D
