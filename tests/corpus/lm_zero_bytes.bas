10 REM THE BYTES OF ZERO RESULTS (MKS$), FROM VARIABLES
20 DEF FNH$(S$)=HEX$(ASC(S$))+" "+HEX$(ASC(MID$(S$,2)))+" "+HEX$(ASC(MID$(S$,3)))+" "+HEX$(ASC(MID$(S$,4)))
30 X=0: Y=3: A=7.25: B=3.75: C=1.1: D=-2.5
40 PRINT "X*Y ";FNH$(MKS$(X*Y));"  Y*X ";FNH$(MKS$(Y*X))
50 Z=X*Y: PRINT "Z ";FNH$(MKS$(Z));"  X/Y ";FNH$(MKS$(X/Y))
60 PRINT "Y-Y ";FNH$(MKS$(Y-Y));"  A-A ";FNH$(MKS$(A-A));"  A+(-A) ";FNH$(MKS$(A+(-A)))
70 PRINT "B-B ";FNH$(MKS$(B-B));"  C-C ";FNH$(MKS$(C-C));"  D-D ";FNH$(MKS$(D-D))
80 PRINT "D+2.5 ";FNH$(MKS$(D+2.5));"  -X ";FNH$(MKS$(-X));"  -(A-A) ";FNH$(MKS$(-(A-A)))
90 PRINT "X+X ";FNH$(MKS$(X+X));"  C*X ";FNH$(MKS$(C*X));"  X/C ";FNH$(MKS$(X/C))
100 PRINT "SIN(X) ";FNH$(MKS$(SIN(X)));"  COS(X) ";FNH$(MKS$(COS(X)));"  TAN(A-A) ";FNH$(MKS$(TAN(A-A)))
110 PRINT "LOG(1) ";FNH$(MKS$(LOG(1)));"  SIN(B-B) ";FNH$(MKS$(SIN(B-B)));"  ATN(X) ";FNH$(MKS$(ATN(X)))
120 E=A-A: F=E*C: G=F+E: PRINT "E ";FNH$(MKS$(E));"  F ";FNH$(MKS$(F));"  G ";FNH$(MKS$(G))
130 FOR I=-2 TO 2: PRINT I;FNH$(MKS$(I));" ";: NEXT: PRINT
140 T=1E-38: PRINT "T/1 ";FNH$(MKS$(T/Y));"  T*.25 ";FNH$(MKS$(T*.25));"  T/4 ";FNH$(MKS$(T/4))
150 P=.25: PRINT "T*P ";FNH$(MKS$(T*P));"  T/C ";FNH$(MKS$(T/C));"  ABS(E) ";FNH$(MKS$(ABS(E)))
160 W=CVS(MKS$(E)): PRINT "CVS ";FNH$(MKS$(W));W;E=0;W=0
