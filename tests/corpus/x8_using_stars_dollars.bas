10 REM check writer: **$ fills, ** pads, $$ floats
20 FOR I=1 TO 5
30 READ A
40 PRINT USING "Pay **$#,###.## |**#####.## |$$####.##";A;A;A
50 NEXT
60 DATA 0.01,12.5,1234.567,99999.99,-42
70 PRINT USING "**$.##";0.5
80 PRINT USING "$$.##";0.5
90 PRINT USING "**.##";0.5
