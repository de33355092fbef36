10 REM INPUT$ reads keys one by one, RETURN included, nothing echoed
20 PRINT "type 5 keys: ";
30 A$=INPUT$(5)
40 PRINT
50 FOR I=1 TO LEN(A$):PRINT ASC(MID$(A$,I,1));:NEXT:PRINT
60 PRINT "password: ";
70 P$=""
80 C$=INPUT$(1):IF C$=CHR$(13) THEN 100
90 P$=P$+C$:PRINT "*";:GOTO 80
100 PRINT:PRINT "length";LEN(P$);"[";P$;"]"
