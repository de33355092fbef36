10 INPUT "Age, height";A%,H
20 PRINT A%;H
30 INPUT "Code";C$
40 PRINT C$
