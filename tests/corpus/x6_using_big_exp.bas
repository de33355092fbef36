10 PRINT USING "##.##^^^^";1.7E38;-1.7E38
20 PRINT USING "##.##^^^^";1D38
30 PRINT USING "#.###############^^^^";1#/3
40 PRINT USING "########.########";1#/7
