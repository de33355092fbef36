10 REM WRITE# numbers and INPUT# them as strings and numbers
20 OPEN "O",#1,"WN.TXT"
30 WRITE #1,1,-2.5,1E-20,12345678,"7"
40 CLOSE
50 OPEN "I",#1,"WN.TXT"
60 INPUT #1,A$,B$,C$,D$,E: PRINT A$;"|";B$;"|";C$;"|";D$;"|";E
70 CLOSE
80 OPEN "I",#1,"WN.TXT"
90 INPUT #1,A,B,C,D,E$: PRINT A;B;C;D;E$
100 CLOSE
