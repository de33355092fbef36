10 PRINT "  N    N^2     N^3    SQR(N)"
20 FOR N=1 TO 10 STEP 3
30 PRINT USING "###  #####  ######  ##.####";N;N^2;N^3;SQR(N)
40 NEXT
