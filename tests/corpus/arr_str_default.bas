10 A$(3)="X": PRINT "[";A$(0);"]";A$(3);LEN(A$(10))
20 PRINT A$(11)
