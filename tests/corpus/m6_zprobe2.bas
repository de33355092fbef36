10 DEF FNH$(S$)=HEX$(ASC(S$))+" "+HEX$(ASC(MID$(S$,2)))+" "+HEX$(ASC(MID$(S$,3)))+" "+HEX$(ASC(MID$(S$,4)))
20 PRINT "A ";FNH$(MKS$(0))
30 X=1.1*3
40 PRINT "B ";FNH$(MKS$(0))
50 PRINT "C ";FNH$(MKS$(0!))
60 Y=0: PRINT "D ";FNH$(MKS$(Y))
70 PRINT "E ";FNH$(MKS$(VAL("0")))
