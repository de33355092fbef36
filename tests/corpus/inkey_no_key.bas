10 A$=INKEY$
20 PRINT LEN(A$);"[";A$;"]"
