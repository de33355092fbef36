10 REM NESTED FUNCTIONS AND PRECEDENCE
20 X = 2: Y = 3
30 PRINT X + Y * X ^ 2 / 4 - 1
40 PRINT -X ^ 2, (-X) ^ 2, X ^ -1
50 PRINT NOT X = Y, NOT (X = Y), X < Y AND Y < 4
60 PRINT X MOD Y * 2, X \ Y + 1, 7 \ 2 * 2, 7 MOD 3 MOD 2
70 PRINT ABS(SGN(-X) * INT(-2.5)), FIX(-2.5), CINT(2.5), CINT(3.5), CINT(-2.5)
80 PRINT SQR(ABS(-16)) + LOG(EXP(1)), ATN(1) * 4
90 PRINT LEN(STR$(X)) + LEN(STR$(-X)), VAL("  12 34"), VAL("1E3X")
100 PRINT 2 ^ 3 ^ 2, (2 ^ 3) ^ 2, 2 ^ (3 ^ 2)
110 PRINT 1 = 1, 1 <> 1, "A" < "B", "AB" > "A", "" = ""
120 END
