10 REM a multiplication table with PRINT USING and a format in a variable
20 F$="####"
30 PRINT "   ";: FOR J=1 TO 9: PRINT USING F$;J;: NEXT: PRINT
40 FOR I=1 TO 9
50 PRINT USING "## ";I;
60 FOR J=1 TO 9: PRINT USING F$;I*J;: NEXT
70 PRINT
80 NEXT
