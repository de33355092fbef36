10 REM user typos that MBASIC half-runs
20 A=5: B=7
30 PRINT "Sum is";A+B;"and product";A*B;"ratio"A/B
40 PRINT "Total:";A+B TO 9
50 PRINT "never"
