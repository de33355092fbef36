10 REM a conversion table with PRINT USING
20 PRINT "   F       C       K"
30 FOR F=-40 TO 220 STEP 20
40 C=(F-32)*5/9
50 PRINT USING "####  ###.##  ###.##";F;C;C+273.15
60 NEXT
