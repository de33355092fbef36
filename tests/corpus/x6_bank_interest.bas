10 REM compound interest table
20 INPUT "Deposit, rate";D,R
30 PRINT "Year      Balance   Interest"
40 B=D
50 FOR Y=1 TO 5
60 I=B*R/100: B=B+I
70 PRINT USING "##   $$###,###.##  $###.##";Y;B;I
80 NEXT
