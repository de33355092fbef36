10 REM PRINT# with commas, TAB and SPC in a file
20 OPEN "O",#1,"Z.TXT"
30 PRINT #1,"a","b","c"
40 PRINT #1,"x";TAB(20);"y";SPC(3);"z"
50 PRINT #1,1,-2;3
60 CLOSE
70 OPEN "I",#1,"Z.TXT"
80 WHILE NOT EOF(1): LINE INPUT #1,L$: PRINT LEN(L$);"[";L$;"]": WEND
90 CLOSE
