10 REM double precision amounts in PRINT USING
20 DEFDBL A-Z
30 P=1000000#:R=.0725#
40 FOR Y=1 TO 5
50 P=P*(1+R)
60 PRINT USING "Year ## $$###,###,###.##";Y;P
70 NEXT
80 PRINT USING "################.##";12345678901234.56#
90 PRINT USING "#.###############";1/3#
100 PRINT USING "##.##^^^^";P
