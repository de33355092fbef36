10 REM a string given to a number field and a number to a string field
20 ON ERROR GOTO 100
30 PRINT USING "###.##";"abc"
40 PRINT USING "\  \";42
50 PRINT USING "!";1
60 PRINT USING "&";"ok"
70 PRINT USING "##";5;"x";6
80 PRINT "end"
90 END
100 PRINT "[ERR";ERR;"line";ERL;"]"
110 RESUME NEXT
