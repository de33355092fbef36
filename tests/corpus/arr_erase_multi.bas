10 DIM A(10),B$(5)
20 A(3)=7: B$(2)="Z"
30 ERASE A,B$
40 PRINT A(3);"[";B$(2);"]"
50 DIM A(2)
60 PRINT A(2)
