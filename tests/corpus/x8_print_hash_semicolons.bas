10 REM PRINT # with trailing semicolons across statements builds one line
20 OPEN "O",#1,"PS.DAT"
30 FOR I=1 TO 5:PRINT #1,I;:NEXT
40 PRINT #1,"end";
50 PRINT #1,
60 PRINT #1,"x";:PRINT #1,"y";:PRINT #1,"z"
70 CLOSE
80 OPEN "I",#1,"PS.DAT"
90 WHILE NOT EOF(1):LINE INPUT #1,L$:PRINT LEN(L$);"[";L$;"]":WEND
100 CLOSE:KILL "PS.DAT"
