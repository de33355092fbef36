10 A#=1234567.891234#
20 PRINT USING "#########.######";A#
30 PRINT USING "##.##";2.675#;2.665
40 PRINT USING "#.#########";1/3;1#/3
50 PRINT USING "###,###,###,###.##";1D15
60 PRINT USING "##";1E20
