10 LINE INPUT "Your full name: ";N$
20 PRINT "Hello, ";N$;"!"
30 LINE INPUT A$
40 PRINT "[";A$;"]"
50 LINE INPUT;"Same line: ";B$
60 PRINT " <- kept";POS(0)
70 INPUT;"Age";G
80 PRINT " years";POS(0)
90 INPUT "Comma"; X$
100 PRINT X$
