10 REM TAB and SPC in PRINT # to a file, read back
20 OPEN "O",#1,"TF.DAT"
30 PRINT #1,"name";TAB(10);"qty";TAB(20);"price"
40 PRINT #1,"apple";TAB(10);3;TAB(20);.5
50 PRINT #1,SPC(5);"indented";TAB(3);"back"
60 PRINT #1,"x";TAB(300);"y"
70 CLOSE
80 OPEN "I",#1,"TF.DAT"
90 WHILE NOT EOF(1):LINE INPUT #1,L$:PRINT LEN(L$);"[";LEFT$(L$,40);"]":WEND
100 CLOSE:KILL "TF.DAT"
