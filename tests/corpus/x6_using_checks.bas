10 REM check writer amounts
20 FOR I=1 TO 5: READ A
30 PRINT USING "Pay exactly **$##,###.## dollars";A
40 NEXT
50 DATA 1.01,25000,0.5,99999.99,123456
