10 INPUT "Number";N
20 PRINT "N=";N
30 INPUT "String";S$
40 PRINT "S=[";S$;"]"
50 INPUT "Two";A,B
60 PRINT A;B
