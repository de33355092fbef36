10 REM PRINT USING ending with ; keeps the line for the next PRINT
20 FOR I=1 TO 3
30 PRINT USING "Item ## ";I;
40 PRINT USING "costs $$#.##";I*2.5;
50 PRINT " each";
60 PRINT USING " (###%)";I*10
70 NEXT
80 PRINT USING "##";1,2,3;
90 PRINT "|";POS(0)
