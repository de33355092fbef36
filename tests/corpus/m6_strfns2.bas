10 A$="  Hello, World  "
20 PRINT "[";LEFT$(A$,INSTR(A$,",")-1);"]"
30 B$="": FOR I=1 TO LEN(A$): C$=MID$(A$,I,1): IF C$<>" " THEN B$=B$+C$
40 NEXT: PRINT B$;LEN(B$)
50 PRINT VAL("  -1.5E+2XYZ");VAL("&HFFFF");VAL("&O777");VAL(".")
60 PRINT STR$(-0.001);STR$(1/3);STR$(2^24)
70 PRINT ASC(MID$(A$,3));CHR$(ASC("a")-32);OCT$(-1);HEX$(255.5)
