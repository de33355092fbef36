10 REM TAB and SPC into a sequential file beyond 80 columns
20 OPEN "O",#1,"TS.TXT"
30 PRINT #1,"a";TAB(90);"b";SPC(100);"c"
40 PRINT #1,STRING$(120,"-");"d"
50 PRINT #1,"e";TAB(5);"f";TAB(3);"g"
60 CLOSE
70 OPEN "I",#1,"TS.TXT"
80 WHILE NOT EOF(1): LINE INPUT #1,L$: PRINT LEN(L$);RIGHT$(L$,3): WEND
90 CLOSE
