10 REM a typed line longer than 255 characters at INPUT and LINE INPUT
20 LINE INPUT "long: ";A$
30 PRINT LEN(A$);RIGHT$(A$,5)
40 INPUT "again";B$
50 PRINT LEN(B$);RIGHT$(B$,5)
