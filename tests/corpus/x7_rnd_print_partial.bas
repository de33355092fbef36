10 REM how much of an overflowing PRINT# reaches the buffer
20 ON ERROR GOTO 200
30 OPEN "R",#1,"PP.DAT",12
40 FIELD #1,12 AS R$
50 LSET R$=""
60 PRINT #1,"ABCDEFGH";
70 PRINT "[";R$;"]"
80 PRINT #1,"IJKLMNOP"
90 PRINT "[";R$;"]"
100 PRINT #1,"Q";
110 PRINT "[";R$;"]"
120 PUT #1,1: PRINT #1,"after put";: PRINT "[";R$;"]"
130 GET #1,1: PRINT #1,"get";: PRINT "[";R$;"]"
140 CLOSE: END
200 PRINT "error";ERR;"line";ERL
210 RESUME NEXT
