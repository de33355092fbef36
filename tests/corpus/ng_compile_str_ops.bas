10 A$="X"-"Y"
20 B=LEN(5)
30 C$=CHR$("A")
