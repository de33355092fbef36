10 REM counting lines with EOF before each LINE INPUT #, including a blank last line
20 OPEN "O",#1,"EC.DAT"
30 PRINT #1,"one":PRINT #1,"":PRINT #1,"three":PRINT #1,""
40 CLOSE
50 OPEN "I",#1,"EC.DAT"
60 N=0
70 IF EOF(1) THEN 100
80 LINE INPUT #1,A$:N=N+1:PRINT N;"[";A$;"]"
90 GOTO 70
100 PRINT "lines";N;"LOF";LOF(1)
110 CLOSE:KILL "EC.DAT"
