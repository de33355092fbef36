10 REM opening more files than allowed
20 ON ERROR GOTO 200
30 FOR I=1 TO 5
40 F$="F"+MID$(STR$(I),2)+".DAT"
50 OPEN "O",I,F$
60 PRINT "opened";I
70 NEXT
80 CLOSE
90 FOR I=1 TO 5:F$="F"+MID$(STR$(I),2)+".DAT":KILL F$:NEXT
100 END
200 PRINT "error";ERR;"opening";I
210 RESUME NEXT
