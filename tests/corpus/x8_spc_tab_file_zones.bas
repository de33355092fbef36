10 REM commas in PRINT # go to 14-column zones on a file line too
20 OPEN "O",#1,"ZZ.DAT"
30 PRINT #1,"a","b","c","d","e","f","g"
40 PRINT #1,1,2;3,-4
50 CLOSE
60 OPEN "I",#1,"ZZ.DAT"
70 WHILE NOT EOF(1):LINE INPUT #1,L$:PRINT LEN(L$);"[";L$;"]":WEND
80 CLOSE:KILL "ZZ.DAT"
