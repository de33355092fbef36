10 FOR I=1 TO 5
20 READ X
30 PRINT USING "+### ###- +#.## #.##-  -##";X;X;X;X;X
40 NEXT
50 DATA 5,-5,0,12.345,-0.4
