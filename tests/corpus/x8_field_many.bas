10 REM one FIELD with many small fields, filled in a loop
20 OPEN "R",#1,"FM.DAT",30
30 FIELD #1,3 AS A$,3 AS B$,3 AS C$,3 AS D$,3 AS E$,15 AS Z$
40 FOR R=1 TO 3
50 LSET A$=STR$(R):LSET B$=STR$(R*2):LSET C$=STR$(R*3):LSET D$="d":LSET E$="eeee"
60 RSET Z$="rec"+STR$(R)
70 PUT #1,R
80 NEXT
90 FOR R=3 TO 1 STEP -1:GET #1,R:PRINT A$;"|";B$;"|";C$;"|";D$;"|";E$;"|";Z$:NEXT
100 CLOSE:KILL "FM.DAT"
