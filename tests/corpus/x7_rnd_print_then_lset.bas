10 REM PRINT# then LSET over part of the same buffer
20 OPEN "R",#1,"PL.DAT",20
30 FIELD #1,10 AS A$,10 AS B$
40 PRINT #1,"1234567890ABCDEFGHIJ";
50 LSET B$="xy"
60 PUT #1,1
70 GET #1,1: PRINT "A=";A$;" B=";B$;"|"
80 PRINT #1,USING "##.## ";3.14159;2.5;
90 PUT #1,2: GET #1,2: PRINT A$;"|";B$;"|"
100 CLOSE
