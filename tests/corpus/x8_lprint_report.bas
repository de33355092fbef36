10 REM a report sent to the printer, with the console showing progress
20 WIDTH LPRINT 60
30 LPRINT "QUARTERLY REPORT";TAB(45);"PAGE 1"
40 LPRINT STRING$(60,"-")
50 FOR Q=1 TO 4
60 READ S
70 LPRINT USING "Quarter # ######.## ";Q;S;
80 LPRINT STRING$(INT(S/1000),"*")
90 PRINT "quarter";Q;"printed, LPOS";LPOS(0)
100 T=T+S
110 NEXT
120 DATA 12000.5,8000,15500.75,3000
130 LPRINT USING "TOTAL     ######.##";T
140 PRINT "done, LPOS";LPOS(0)
