10 A%=-32768: B#=12345678.9#: C!=1.5
20 PRINT USING "######";A%;B#;C!
30 PRINT USING "##.##";A%
40 PRINT USING "##########.##";B#*100
50 PRINT USING "#.##^^^^";A%;B#
