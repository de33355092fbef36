10 A$="HELLO"
20 PRINT LEFT$(A$,10);"|";RIGHT$(A$,0);"|";MID$(A$,3,100);"|";MID$(A$,6);"|"
30 PRINT LEFT$(A$,256)
