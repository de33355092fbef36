10 REM DATA numbers read as strings, odd forms
20 FOR I=1 TO 8: READ A$: PRINT "[";A$;"]";: NEXT: PRINT
30 RESTORE
40 FOR I=1 TO 8: READ X: PRINT X;: NEXT: PRINT
50 DATA 1,+2,-3,.5,1E3,  7  ,&H10,&O17
