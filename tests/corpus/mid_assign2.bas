10 A$="ABCDEFGH"
20 MID$(A$,3,2)="XYZ": PRINT A$
30 MID$(A$,7)="1234": PRINT A$
40 MID$(A$,1,0)="Q": PRINT A$
50 B$="": MID$(B$,1)="A": PRINT "[";B$;"]"
60 MID$(A$,9)="Z": PRINT A$
