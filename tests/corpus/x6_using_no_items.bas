10 PRINT USING "Hello ##";
20 PRINT "x"
30 PRINT USING "just text"
40 PRINT "y"
