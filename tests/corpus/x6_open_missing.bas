10 PRINT "Looking for the data file"
20 OPEN "I",#1,"DATA1.TXT"
30 PRINT "found it"
