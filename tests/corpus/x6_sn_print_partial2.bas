10 PRINT "one";"two",3 4;5 TO 6
20 PRINT "x"
