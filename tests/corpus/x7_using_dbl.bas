10 REM doubles through PRINT USING
20 A#=1234567890.12345#
30 PRINT USING "###########.#####";A#
40 PRINT USING "##,###,###,###.##";A#
50 PRINT USING "#.##########^^^^";A#
60 B#=1#/7
70 PRINT USING "#.################";B#
80 PRINT USING "$$###,###.##";A#/1000
90 C#=-0.000001#: PRINT USING "##.#########";C#
