10 S$="THE QUICK BROWN FOX"
20 W$="":R$=""
30 FOR I=1 TO LEN(S$)
40 C$=MID$(S$,I,1)
50 IF C$=" " THEN R$=W$+" "+R$:W$="" ELSE W$=W$+C$
60 NEXT
70 R$=W$+" "+R$
80 PRINT R$;"|"
