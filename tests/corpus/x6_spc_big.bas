10 PRINT "a";SPC(255);"b"
20 PRINT "c";SPC(256);"d"
