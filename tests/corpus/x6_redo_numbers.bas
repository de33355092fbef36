10 INPUT "Enter price";P
20 INPUT "Quantity";Q%
30 PRINT USING "Cost: $$#,###.##";P*Q%
40 INPUT "Ok (Y/N)";A$
50 IF A$<>"Y" AND A$<>"y" THEN 10
60 PRINT "thanks"
