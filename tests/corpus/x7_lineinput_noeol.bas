10 REM a last line with no line end, and a line with only spaces
20 OPEN "O",#1,"NE.TXT"
30 PRINT #1,"   "
40 PRINT #1,"last";
50 CLOSE
60 OPEN "I",#1,"NE.TXT"
70 LINE INPUT #1,A$: PRINT "[";A$;"]";EOF(1)
80 LINE INPUT #1,B$: PRINT "[";B$;"]";EOF(1)
90 CLOSE
100 OPEN "I",#1,"NE.TXT": INPUT #1,C$: PRINT "[";C$;"]";EOF(1): CLOSE
