10 A#=3.14159265358979#
20 PRINT USING "#.##############";A#
30 PRINT USING "###.###";A#*100#
40 PRINT USING "##.##^^^^";A#
50 PRINT USING "#.#####^^^^";1#/7#
60 PRINT USING "$$##,###.##";12345.678#
