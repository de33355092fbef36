10 REM MORSE CODE
20 DIM M$(26)
30 FOR I = 1 TO 26: READ M$(I): NEXT
40 DATA .-,-...,-.-.,-..,.,..-.,--.,....,..,.---,-.-,.-..,--,-.,---,.--.,--.-,.-.,...,-,..-,...-,.--,-..-,-.--,--..
50 T$ = "SOS HELP Me 42"
60 FOR I = 1 TO LEN(T$)
70 C = ASC(MID$(T$, I, 1))
80 IF C >= 97 THEN C = C - 32
90 IF C = 32 THEN PRINT "/ "; : GOTO 120
100 IF C < 65 OR C > 90 THEN PRINT "? "; : GOTO 120
110 PRINT M$(C - 64); " ";
120 NEXT I
130 PRINT
