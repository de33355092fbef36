10 REM a menu program chaining to a part and starting at a given line (MBASIC)
20 COMMON C
30 C=2
40 PRINT "menu chains to part, choice";C
50 CHAIN "PARTS",1000+C*100
