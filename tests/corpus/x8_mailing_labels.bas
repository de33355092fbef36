10 REM mailing labels from a file, three fields a record
20 OPEN "O",#1,"ML.DAT"
30 FOR I=1 TO 3:READ A$,B$,C$:WRITE #1,A$,B$,C$:NEXT
40 DATA "Mr. J. Doe","12 Elm St.","Annapolis, MD 21402"
50 DATA "Ms. A. Roe","Apt. 4, 9 Oak Ave","Baltimore, MD"
60 DATA "Dr. Who","","Nowhere"
70 CLOSE
80 OPEN "I",#1,"ML.DAT"
90 WHILE NOT EOF(1)
100 INPUT #1,A$,B$,C$
110 PRINT "+";STRING$(24,"-");"+"
120 PRINT "| ";A$;TAB(26);"|"
130 IF B$<>"" THEN PRINT "| ";B$;TAB(26);"|"
140 PRINT "| ";C$;TAB(26);"|"
150 WEND
160 PRINT "+";STRING$(24,"-");"+"
170 CLOSE:KILL "ML.DAT"
