10 WRITE "a",1,-2.5,"b c"
20 WRITE
30 WRITE 1E20;1D-20
40 A$="x,y": WRITE A$,LEN(A$)
50 WRITE "quote"+CHR$(34)+"d"
