10 PRINT USING "#.##^^^^^";1.5E-30
20 PRINT USING "#.##^^^^^";1.5E-30#
30 PRINT USING "#.##^^^^^";2.5
40 PRINT USING "##^^^^^^";2.5#
50 PRINT USING "^^^^^";2.5
60 PRINT USING "#^^^^^^^^";2
