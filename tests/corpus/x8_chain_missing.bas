10 REM CHAIN to a program that is not on the disk, trapped
20 ON ERROR GOTO 100
30 PRINT "trying NOSUCH"
40 CHAIN "NOSUCH"
50 PRINT "after chain"
60 END
100 PRINT "ERR";ERR;"ERL";ERL
110 RESUME 50
