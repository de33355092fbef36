10 REM depreciation schedule
20 C=12000: S=2000: L=5
30 D=(C-S)/L
40 PRINT "Year  Depreciation    Book value"
50 B=C
60 FOR Y=1 TO L
70 B=B-D
80 PRINT USING " ##    $$##,###.##   $$###,###.##";Y;D;B
90 NEXT
100 PRINT USING "Total depreciated: **$###,###.##";C-B
