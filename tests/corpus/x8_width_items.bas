10 REM WIDTH 30: numbers and strings that do not fit go to the next line
20 WIDTH 30
30 FOR I=1 TO 12:PRINT I*37;:NEXT:PRINT
40 FOR I=1 TO 6:PRINT "word";I;:NEXT:PRINT
50 PRINT 1,2,3
60 PRINT "x";TAB(28);"abcdef"
70 A$=STRING$(29,"a"):PRINT A$;"b";"c"
80 PRINT 1E+20;1E+20;1E+20
90 PRINT USING "#####.##";1;2;3;4;5
100 WIDTH 15
110 PRINT "a","b","c"
