10 REM adding records at the end of a random file in two sessions
20 FOR S=1 TO 2
30 OPEN "R",#1,"RL.DAT",16
40 FIELD #1,16 AS T$
50 N=LOF(1)*128/16
60 PRINT "session";S;"finds";N;"records (LOF";LOF(1);")"
70 FOR I=1 TO 5:LSET T$="s"+STR$(S)+" r"+STR$(N+I):PUT #1,N+I:NEXT
80 CLOSE
90 NEXT
100 OPEN "R",#1,"RL.DAT",16:FIELD #1,16 AS T$
110 FOR I=1 TO 16 STEP 3:GET #1,I:PRINT I;T$:NEXT
120 CLOSE:KILL "RL.DAT"
