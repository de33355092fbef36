10 REM PRINT USING with a number for a string field and no fields
20 ON ERROR GOTO 100
30 PRINT USING "!";5
40 PRINT USING "###";"x"
50 PRINT USING "no fields here";1
70 PRINT "end": END
100 PRINT "error";ERR;"line";ERL: RESUME NEXT
