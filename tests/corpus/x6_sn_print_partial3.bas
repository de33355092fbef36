10 A=5: PRINT "val";A;: PRINT "next";(A+;7
