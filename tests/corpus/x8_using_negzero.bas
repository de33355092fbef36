10 REM rounding to zero, negative zero and tiny numbers in PRINT USING
20 DATA -0.004,0.004,-0.005,0.005,-0.5,0.5,-1E-20,0
30 FOR I=1 TO 8
40 READ X
50 PRINT USING "##.## ";X;
60 PRINT USING "+#.## ";X;
70 PRINT USING "#.##- ";X;
80 PRINT USING "**.#";X
90 NEXT
