10 REM E-format fields at the edges
20 PRINT USING "#^^^^";1;9.5;10;0.1
30 PRINT USING ".#^^^^";1;-1
40 PRINT USING "##.#^^^^";99.96;-99.96
50 PRINT USING "+.##^^^^";0.00123
