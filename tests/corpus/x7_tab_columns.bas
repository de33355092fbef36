10 REM columns with TAB, some items longer than their column
20 FOR I=1 TO 4
30 READ A$,B$,C$
40 PRINT A$;TAB(10);B$;TAB(20);C$
50 NEXT
60 DATA one,two,three,eleven letters,x,y,a,"twenty chars long..",z,,,end
