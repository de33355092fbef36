10 REM signs in PRINT USING: leading + and trailing + or - on each value
20 FOR I=1 TO 5
30 READ X
40 PRINT USING "+#### ####+ ####- +$##.##";X;X;X;X
50 NEXT
60 DATA 5,-5,0,1234,-123
70 PRINT USING "+.###";-0.5;0.5
80 PRINT USING "-###";7
90 PRINT USING "###.##+";-1.005
