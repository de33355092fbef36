10 REM reading a file of records with a missing last field
20 OPEN "O",#1,"MF.DAT"
30 WRITE #1,"Ann",30,"NY"
40 WRITE #1,"Bob",25
50 CLOSE
60 ON ERROR GOTO 200
70 OPEN "I",#1,"MF.DAT"
80 FOR I=1 TO 2
90 INPUT #1,N$,A,C$
100 PRINT N$;A;"[";C$;"]"
110 NEXT
120 CLOSE:KILL "MF.DAT":END
200 PRINT "ERR";ERR;"in";ERL;"with N$=";N$;"A=";A;"C$=";C$
210 RESUME 120
