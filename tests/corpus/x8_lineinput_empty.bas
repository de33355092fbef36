10 REM LINE INPUT of empty lines and of lines with only spaces
20 FOR I=1 TO 4
30 LINE INPUT "> ";L$
40 PRINT I;LEN(L$);"[";L$;"]"
50 NEXT
