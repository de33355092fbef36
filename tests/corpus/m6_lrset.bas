10 A$="ABCDEF": LSET A$="XY": PRINT "[";A$;"]"
20 RSET A$="Z": PRINT "[";A$;"]"
30 B$=SPACE$(3): LSET B$="TOOLONG": PRINT "[";B$;"]"
40 C$="": RSET C$="Q": PRINT "[";C$;"]"
