10 REM PRINT USING with commas between items and a trailing separator
20 PRINT USING "## ";1,2,3
30 PRINT USING "##";4;5;
40 PRINT "|"
50 PRINT USING "& ";"a","b";
60 PRINT USING "!";"z"
70 PRINT "x";: PRINT USING "###";7
