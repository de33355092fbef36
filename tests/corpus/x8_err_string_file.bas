10 REM building a long record string: String too long, trapped, then cut
20 ON ERROR GOTO 200
30 OPEN "O",#1,"SL.DAT"
40 R$=""
50 FOR I=1 TO 30
60 R$=R$+"item"+STR$(I)+","
70 NEXT
80 PRINT #1,R$
90 CLOSE
100 OPEN "I",#1,"SL.DAT":LINE INPUT #1,A$:CLOSE
110 PRINT LEN(A$);RIGHT$(A$,12)
120 KILL "SL.DAT":END
200 PRINT "ERR";ERR;"at I=";I;"len";LEN(R$)
210 PRINT #1,R$:R$="":RESUME NEXT
