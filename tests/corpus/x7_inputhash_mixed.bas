10 REM INPUT# of mixed separators
20 OPEN "O",#1,"MX.TXT"
30 PRINT #1,"12, 34 ,56"
40 PRINT #1,"""quoted, comma"",plain text"
50 PRINT #1,"  7  8"
60 PRINT #1,"-1.5E2,+3,.5"
70 CLOSE
80 OPEN "I",#1,"MX.TXT"
90 INPUT #1,A,B,C: PRINT A;B;C
100 INPUT #1,X$,Y$: PRINT "[";X$;"][";Y$;"]"
110 INPUT #1,D,E: PRINT D;E
120 INPUT #1,F,G,H: PRINT F;G;H
130 PRINT EOF(1)
140 CLOSE
