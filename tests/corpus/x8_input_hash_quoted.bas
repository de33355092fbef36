10 REM INPUT # of quoted and unquoted items with commas and spaces
20 OPEN "O",#1,"Q.DAT"
30 PRINT #1,CHR$(34);"a, b";CHR$(34);",  c  ,";CHR$(34);CHR$(34);",d"
40 PRINT #1,"  12  , -3.5E2 ,&H1F"
50 PRINT #1,"x";CHR$(34);"y";CHR$(34);"z"
60 CLOSE
70 OPEN "I",#1,"Q.DAT"
80 FOR I=1 TO 4:INPUT #1,A$:PRINT I;"[";A$;"]":NEXT
90 INPUT #1,X,Y,Z:PRINT X;Y;Z
100 INPUT #1,B$:PRINT "[";B$;"]"
110 PRINT "EOF";EOF(1)
120 CLOSE:KILL "Q.DAT"
