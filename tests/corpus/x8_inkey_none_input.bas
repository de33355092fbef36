10 REM INKEY$ returns nothing at once; INPUT then reads the line
20 C=0
30 FOR I=1 TO 20:IF INKEY$="" THEN C=C+1
40 NEXT
50 PRINT "empty polls";C
60 INPUT "Now type";A$
70 PRINT "you typed ";A$
80 K$=INKEY$:PRINT "after INPUT inkey len";LEN(K$)
