10 PRINT USING "###.##";"abc"
20 PRINT "after"
