10 REM VAL OF ODD STRINGS
20 DATA "1 2 3","+-5","--5","1E","1E+","1.2.3",".5E1","12%","&HZZ","&O9","1D400","  -  3"
30 FOR I=1 TO 12: READ S$: PRINT "[";S$;"]";VAL(S$): NEXT
