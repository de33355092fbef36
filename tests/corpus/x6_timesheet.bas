10 REM weekly hours
20 DIM H(7): D$="MonTueWedThuFriSatSun"
30 FOR I=1 TO 7
40 PRINT MID$(D$,I*3-2,3);
50 INPUT " hours";H(I)
60 IF H(I)<0 OR H(I)>24 THEN PRINT "impossible": GOTO 40
70 NEXT
80 T=0: FOR I=1 TO 7: T=T+H(I): NEXT
90 PRINT USING "Total ##.# h, overtime ##.# h";T;-(T>40)*(T-40)
