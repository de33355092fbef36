10 DEF FNP$(X)=STR$(ASC(MKS$(X)))+STR$(ASC(MID$(MKS$(X),2)))+STR$(ASC(MID$(MKS$(X),3)))+STR$(ASC(MID$(MKS$(X),4)))
20 FOR I=1 TO 8
30 READ A,D
40 PRINT FNP$(A*(1/D));" |";FNP$(A/D);" |";FNP$((1/D)*A);" |";FNP$(A*(2/D));" |";FNP$(A*(1/D)+0)
50 Q=1/D:PRINT FNP$(A*Q);" |";FNP$(A*(1/(D)));" |";FNP$(A*(1!/D))
60 NEXT
70 DATA 2.2,3.3,1.7,2.9,5.1,7.3,1E-38,2,3.7,1.3,9.9,6.1,1,3,100.1,11.3
