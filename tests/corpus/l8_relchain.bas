10 REM CHAINS OF RELATIONS
20 A = 1: B = 2: C = 3
30 PRINT A < B < C, C > B > A, A = B = 0, (A < B) + (B < C)
40 PRINT A < B = -1, 1 < 2 < 3 < 4
50 IF A < B < C THEN PRINT "CHAIN TRUE" ELSE PRINT "CHAIN FALSE"
60 PRINT "ABC" < "ABD", "ABC" < "AB", "A" = "A ", -("X" > "")
70 PRINT A => B, A =< B, A >< B, A <> B
