10 PRINT USING "&";"text"
20 PRINT USING "&";5
30 PRINT "after"
