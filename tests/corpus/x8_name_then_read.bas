10 REM rotate three backup files with NAME, checking each one's contents
20 FOR I=1 TO 3
30 OPEN "O",#1,"LOG"+MID$(STR$(I),2)+".DAT":PRINT #1,"generation";I:CLOSE
40 NEXT
50 KILL "LOG3.DAT"
60 NAME "LOG2.DAT" AS "LOG3.DAT"
70 NAME "LOG1.DAT" AS "LOG2.DAT"
80 OPEN "O",#1,"LOG1.DAT":PRINT #1,"generation new":CLOSE
90 FOR I=1 TO 3
100 F$="LOG"+MID$(STR$(I),2)+".DAT"
110 OPEN "I",#1,F$:LINE INPUT #1,A$:CLOSE
120 PRINT F$;": ";A$
130 KILL F$
140 NEXT
