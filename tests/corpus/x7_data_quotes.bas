10 REM DATA quoting
20 FOR I=1 TO 7: READ A$: PRINT I;"[";A$;"]";LEN(A$): NEXT
30 DATA "a,b", c d ,"x"
40 DATA  lead,trail   ,"semi;colon"
50 DATA 'apostrophe'
