10 REM LINE INPUT from the console
20 LINE INPUT "Your full name: ";N$
30 LINE INPUT A$
40 PRINT "[";N$;"] [";A$;"]"
50 LINE INPUT;"same line? ";B$
60 PRINT "<";B$;">"
70 INPUT "Age";A
80 PRINT N$;" is";A
