10 REM PRINT# with commas makes zones: reading them back as numbers and strings
20 OPEN "O",#1,"PZ.TXT"
30 PRINT #1,1,2,3
40 PRINT #1,"a","b","c"
50 CLOSE
60 OPEN "I",#1,"PZ.TXT"
70 INPUT #1,X,Y,Z: PRINT X;Y;Z
80 INPUT #1,A$: PRINT "[";A$;"]"
90 CLOSE
