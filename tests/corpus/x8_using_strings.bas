10 REM string fields: ! \ \ & with short and long names
20 FOR I=1 TO 5
30 READ F$,L$
40 PRINT USING "!. \      \ &";F$;L$;L$+"!"
50 NEXT
60 DATA Ada,Lovelace,B,Bo,,Nobody,Christopher,Columbus-of-Genoa,x,""
70 PRINT USING "\\";"WXYZ"
80 PRINT USING "\ \ \ \";"AB";"CD";"EF"
90 PRINT USING "!";"first";"second";"third"
100 PRINT USING "&-&";"a";"b";"c"
