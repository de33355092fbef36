10 REM CLEAR closes files and forgets variables
20 A=5:B$="kept?"
30 OPEN "O",#1,"CL.DAT":PRINT #1,"before clear"
40 CLEAR
50 PRINT "A=";A;"B$=[";B$;"]"
60 OPEN "I",#1,"CL.DAT"
70 LINE INPUT #1,L$:PRINT L$
80 CLOSE
90 OPEN "A",#1,"CL.DAT":PRINT #1,"after":CLOSE
100 OPEN "I",#1,"CL.DAT"
110 WHILE NOT EOF(1):LINE INPUT #1,L$:PRINT ">";L$:WEND
120 CLOSE:KILL "CL.DAT"
