10 F$="Name: \          \  Age: ###"
20 FOR I=1 TO 3: READ N$,A: PRINT USING F$;N$;A: NEXT
30 DATA "Christopher Columbus",541,"Al",7,"",-1
40 G$=F$+"!": PRINT USING G$;"x";1
