10 REM wait for a key with INKEY$, with a timeout count
20 PRINT "Press any key"
30 FOR T=1 TO 200
40 K$=INKEY$:IF K$<>"" THEN 70
50 NEXT T
60 PRINT "timed out":GOTO 80
70 PRINT "got ";K$;" after";T
80 INPUT "Name";N$
90 PRINT "Hi ";N$
