10 REM opening a missing file, trapped, then creating it
20 ON ERROR GOTO 200
30 F$="NOTHERE.DAT"
40 OPEN "I",#1,F$
50 PRINT "opened"
60 LINE INPUT #1,A$: PRINT A$
70 CLOSE: END
200 PRINT "error";ERR;"at";ERL
210 IF ERR<>53 THEN ON ERROR GOTO 0
220 OPEN "O",#1,F$: PRINT #1,"made by the handler": CLOSE
230 RESUME
