10 REM PRINT USING literal characters and the _ escape
20 PRINT USING "_#_#_# item ##";5
30 PRINT USING "Rate: ##_%";42
40 PRINT USING "__ ##.# __";3.14159
50 PRINT USING "(###) ###-####";555;867;5309
60 PRINT USING "Part _! is !";"XYZ"
70 PRINT USING "_&amp;& done";"here"
80 PRINT USING "[\  \][\\][&]";"ABCDEFG";"QQQ";"tail"
90 PRINT USING "ends with _";1
100 A$="##.##":B$="x"+A$+"y"
110 PRINT USING B$;1.234;56.789;-0.5
120 PRINT USING "###";1000;-99;-100
130 PRINT USING ".##";0.456;1.5
