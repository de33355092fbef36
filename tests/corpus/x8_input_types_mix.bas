10 REM integer overflow and odd numbers typed at INPUT
20 DEFINT I
30 FOR K=1 TO 5
40 INPUT "Integer";I
50 PRINT "I=";I
60 NEXT
70 INPUT "Double";D#
80 PRINT D#
90 INPUT "Hex";H
100 PRINT H
