10 REM money columns with PRINT USING
20 FOR I=1 TO 8: READ A
30 PRINT USING "$$#,###.##  **#,###.##  ##,###.##-  +#####";A;A;A;A
40 NEXT
50 DATA 0,.004,.005,-.005,1234.5,-1234.5,99999.99,-0.01
