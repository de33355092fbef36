10 A$="HELLO"
20 MID$(A$,6)="X"
