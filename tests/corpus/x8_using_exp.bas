10 REM a table of powers in exponential PRINT USING forms
20 FOR I=-3 TO 6 STEP 3
30 X=7^I
40 PRINT USING "#.##^^^^ ##.###^^^^ +.####^^^^ ###^^^^^";X;X;X;X
50 NEXT
60 PRINT USING "##.##^^^^-";-12345
70 PRINT USING "**#.#^^^^";123
80 PRINT USING "$#.##^^^^";0.00123
90 PRINT USING "#.#^^^^";1E+38;-1E-38
100 D#=1.23456789012345D+20
110 PRINT USING "##.##########^^^^";D#
