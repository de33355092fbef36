10 REM WRITE# into records too short for the items
20 ON ERROR GOTO 200
30 OPEN "R",#1,"WS.DAT",8
40 FIELD #1,8 AS R$
50 LSET R$="": WRITE #1,"abc": PRINT "[";R$;"]"
60 PUT #1,1: LSET R$="": WRITE #1,"abcdef": PRINT "[";R$;"]"
70 PUT #1,1: LSET R$="": WRITE #1,"abcdefgh": PRINT "[";R$;"]"
80 CLOSE: END
200 PRINT "error";ERR;"line";ERL: RESUME NEXT
