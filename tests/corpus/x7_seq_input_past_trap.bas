10 REM reading a file of pairs with one missing, trapped
20 ON ERROR GOTO 200
30 OPEN "O",#1,"PAIRS.TXT": PRINT #1,"a,1": PRINT #1,"b,2": PRINT #1,"c": CLOSE
40 OPEN "I",#1,"PAIRS.TXT"
50 WHILE NOT EOF(1)
60 INPUT #1,N$,V
70 PRINT N$;V
80 WEND
90 CLOSE: PRINT "end": END
200 PRINT "error";ERR;"line";ERL;"N$=";N$;"V=";V
210 RESUME 90
