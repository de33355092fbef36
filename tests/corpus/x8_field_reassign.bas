10 REM assigning a field variable with = unties it from the buffer
20 OPEN "R",#1,"FR.DAT",10
30 FIELD #1,10 AS B$
40 LSET B$="buffer"
50 PUT #1,1
60 B$="plain"
70 PUT #1,2
80 LSET B$="new"
90 PUT #1,3
100 FIELD #1,10 AS B$
110 FOR I=1 TO 3:GET #1,I:PRINT I;"[";B$;"]":NEXT
120 CLOSE:KILL "FR.DAT"
