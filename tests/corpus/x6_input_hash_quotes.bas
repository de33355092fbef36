10 OPEN "O",#1,"IQ.TXT"
20 PRINT #1,CHR$(34);"a, b";CHR$(34);",";CHR$(34);"c";CHR$(34)
30 PRINT #1,"   lead,trail   "
40 PRINT #1,"1,2,3"
50 CLOSE
60 OPEN "I",#1,"IQ.TXT"
70 INPUT #1,A$,B$: PRINT "[";A$;"][";B$;"]"
80 INPUT #1,C$,D$: PRINT "[";C$;"][";D$;"]"
90 INPUT #1,X,Y,Z: PRINT X+Y+Z
100 PRINT EOF(1)
110 CLOSE
