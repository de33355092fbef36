10 REM DATA items of numbers with signs, spaces and exponents
20 FOR I=1 TO 9: READ X: PRINT X;: NEXT: PRINT
30 DATA  -1 , + 2,3E2,-4.5E-1, 6D1,.7, 8. , 1E+3 ,-0
40 RESTORE: FOR I=1 TO 9: READ X$: PRINT "[";X$;"]";: NEXT: PRINT
