10 S$="The rain in Spain stays mainly"
20 V=0:U=0
30 FOR I=1 TO LEN(S$):C$=MID$(S$,I,1)
40 IF INSTR("AEIOUaeiou",C$) THEN V=V+1
50 IF C$>="A" AND C$<="Z" THEN U=U+1
60 NEXT
70 PRINT "VOWELS";V;"CAPITALS";U;"LENGTH";LEN(S$)
