10 DIM W$(6): FOR I=1 TO 6: READ W$(I): NEXT
20 FOR I=1 TO 5: FOR J=I+1 TO 6
30 IF W$(J)<W$(I) THEN SWAP W$(I),W$(J)
40 NEXT J,I
50 FOR I=1 TO 6: PRINT "[";W$(I);"]";: NEXT: PRINT
60 PRINT "A "="A";"A"="A";"a"<"B";CHR$(0)<""
70 DATA pear,Apple,"apple ",apple,"",Zed
