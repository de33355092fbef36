10 REM PRINT# over FIELD variables, then the fields
20 OPEN "R",#1,"MF.DAT",20
30 FIELD #1,5 AS A$,5 AS B$,10 AS C$
40 LSET A$="": LSET B$="": LSET C$=""
50 PRINT #1,"12345678";
60 PRINT "[";A$;"][";B$;"][";C$;"]"
70 LSET C$="tail"
80 PRINT #1,"XY";
90 PRINT "[";A$;"][";B$;"][";C$;"]"
100 PUT #1,1: GET #1,1: PRINT "[";A$;B$;C$;"]"
110 CLOSE
