10 REM LINE INPUT with and without a prompt, and INPUT's prompt forms
20 LINE INPUT A$
30 PRINT "1:";A$
40 LINE INPUT "";B$
50 PRINT "2:";B$
60 LINE INPUT "Q? ";C$
70 PRINT "3:";C$
80 INPUT "x";X
90 INPUT "y",Y
100 INPUT Z
110 PRINT X;Y;Z
