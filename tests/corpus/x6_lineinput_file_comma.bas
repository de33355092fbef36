10 OPEN "O",#1,"Q.TXT"
20 PRINT #1,"a, b, c"
30 PRINT #1,"""quoted"", then"
40 PRINT #1,"  spaces  "
50 CLOSE
60 OPEN "I",#1,"Q.TXT"
70 INPUT #1,A$,B$,C$: PRINT "[";A$;"][";B$;"][";C$;"]"
80 INPUT #1,D$,E$: PRINT "[";D$;"][";E$;"]"
90 INPUT #1,F$: PRINT "[";F$;"]"
100 PRINT EOF(1)
110 CLOSE
