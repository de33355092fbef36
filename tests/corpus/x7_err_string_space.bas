10 REM string too long, trapped
20 ON ERROR GOTO 100
30 A$="x"
40 FOR I=1 TO 10: A$=A$+A$: PRINT LEN(A$);: NEXT
50 PRINT: PRINT "final";LEN(A$)
60 END
100 PRINT: PRINT "error";ERR;"at";ERL;"with";LEN(A$)
110 RESUME 50
