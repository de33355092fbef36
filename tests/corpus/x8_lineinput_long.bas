10 REM LINE INPUT of a long line, with commas and quotes kept
20 LINE INPUT "Text: ";T$
30 PRINT LEN(T$)
40 PRINT T$
50 LINE INPUT T2$
60 PRINT "[";T2$;"]"
70 LINE INPUT;"same line: ";T3$
80 PRINT "|";T3$;"|"
90 C=0:FOR I=1 TO LEN(T$):IF MID$(T$,I,1)="," THEN C=C+1
100 NEXT:PRINT C;"commas"
