10 A$="3": B=4
20 PRINT A$+STR$(B);VAL(A$)+B
30 C$=A$+B
