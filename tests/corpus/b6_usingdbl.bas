10 REM PRINT USING WITH DOUBLES
20 A#=1234567.891234#: B#=-0.000123456789#: C#=1D+15
30 PRINT USING "#########.####";A#
40 PRINT USING "+##.#####^^^^";B#
50 PRINT USING "**$########.##";A#
60 PRINT USING "###,###,###.##";A#
70 PRINT USING "#.##^^^^^";C#
80 PRINT USING "##.##";C#
90 PRINT USING "###.##-";B#;-A#
100 PRINT USING "&  !  \  \";"ABC";"DEF";"GHIJK"
110 PRINT A#;B#;C#
