10 REM numbers too wide for their field
20 PRINT USING "##.#";123.4;-12.3;99.96;-9.96
30 PRINT USING "$#.##";12.5
40 PRINT USING "###";-100;1000;-99.6
50 PRINT USING "#.##^^^^";-1E-20;1.5E+30
60 PRINT USING "**#";-5;5;55555
70 PRINT USING ",##";1
