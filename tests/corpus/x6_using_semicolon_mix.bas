10 A=1.5: B$="ok"
20 PRINT "Value:";: PRINT USING "##.##";A;: PRINT " status: ";B$
30 PRINT USING "##.## ";A,A*2;A*3
40 PRINT USING B$+" ##";5
