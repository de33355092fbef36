10 REM PRINT USING in its forms
20 A=1234.567: B=-0.5: C=7
30 PRINT USING "#####";A;B;C
40 PRINT USING "#####.###";A;B;C
50 PRINT USING "+#####.##";A;B;C
60 PRINT USING "#####.##-";A;B;C
70 PRINT USING "**####.##";A;B;C
80 PRINT USING "$$####.##";A;B;C
90 PRINT USING "**$###.##";A;B;C
100 PRINT USING "##,###.##";A;B;C
110 PRINT USING "##.##^^^^";A;B;C
120 PRINT USING "+.###^^^^";A;B;C
130 PRINT USING "###.##^^^^^";A
140 PRINT USING "_#_#";5
150 PRINT USING "Total: ### units, ##.#%";C;B*100
