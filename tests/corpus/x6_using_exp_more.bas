10 FOR I=1 TO 5: READ X
20 PRINT USING "+#.####^^^^  ##.##^^^^-  .####^^^^";X;X;X
30 NEXT
40 DATA 6.02E23,-1.6E-19,1,99999,-.00001
50 PRINT USING "#.##^^^";5
60 PRINT USING "#.##^^^^^^";5
