10 REM open a file that may not exist; create it on File not found
20 ON ERROR GOTO 200
30 F$="CONFIG.DAT"
40 OPEN "I",#1,F$
50 INPUT #1,S$,V
60 PRINT "setting ";S$;"=";V
70 CLOSE #1
80 T=T+1:IF T<3 THEN 40
90 KILL F$
100 PRINT "done"
110 END
200 IF ERR<>53 THEN PRINT "error";ERR;"in";ERL:END
210 PRINT "no ";F$;", making one (ERL";ERL;")"
220 OPEN "O",#1,F$:WRITE #1,"speed",42:CLOSE #1
230 RESUME
