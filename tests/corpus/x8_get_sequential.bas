10 REM GET and PUT without record numbers go one record at a time
20 OPEN "R",#1,"GS.DAT",5
30 FIELD #1,5 AS R$
40 FOR I=1 TO 4:LSET R$="R"+STR$(I):PUT #1:NEXT
50 PRINT "LOC";LOC(1);"LOF";LOF(1)
60 GET #1,2
70 GET #1:PRINT "after 2: ";R$;" LOC";LOC(1)
80 GET #1:PRINT R$
90 GET #1:PRINT "past end [";R$;"]";LOC(1)
100 CLOSE
110 OPEN "R",#1,"GS.DAT",5:FIELD #1,5 AS R$
120 GET #1:PRINT "first after reopen: ";R$
130 CLOSE:KILL "GS.DAT"
