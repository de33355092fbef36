10 REM quotes inside typed strings
20 FOR I=1 TO 5
30 INPUT "Say";S$
40 PRINT LEN(S$);"[";S$;"]"
50 NEXT
