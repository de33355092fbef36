10 LINE INPUT;"First: ";A$
20 LINE INPUT;" Second: ";B$
30 PRINT
40 PRINT "[";A$;"][";B$;"]"
50 INPUT;X,Y
60 PRINT "=";X+Y
70 INPUT;"S";S$
80 PRINT ":";S$
