10 REM control characters in PRINT and their effect on POS
20 PRINT "a";CHR$(9);"b";POS(0)
30 PRINT "abc";CHR$(13);"x";POS(0)
40 PRINT "12";CHR$(8);"3";POS(0)
50 PRINT "bell";CHR$(7);POS(0)
60 PRINT CHR$(10);"lf";POS(0)
