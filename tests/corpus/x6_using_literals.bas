10 PRINT USING "Item _# ## costs _$##.## each_!";5;3.5
20 PRINT USING "100_% sure: ###";42
30 PRINT USING "__ ## __";7
40 PRINT USING "ratio ##.## to ##.##; done";1.25;2.5;3.75
50 PRINT USING "no fields here";1
60 PRINT USING "#_";8
70 PRINT USING "x_";8
