10 WIDTH 25
20 FOR I=1 TO 15: PRINT I*111;: NEXT: PRINT
30 PRINT "abcdefghij","klmnopqrstu","v"
40 PRINT USING "###########";1;2;3
50 PRINT POS(0)
60 PRINT TAB(24);"x";TAB(2);"y"
