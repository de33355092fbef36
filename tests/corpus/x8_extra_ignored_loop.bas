10 REM answers with more items than asked: ?Extra ignored each time
20 FOR I=1 TO 3
30 INPUT "x,y";X,Y
40 PRINT "product";X*Y
50 NEXT
