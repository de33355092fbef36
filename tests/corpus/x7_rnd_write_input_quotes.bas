10 REM WRITE# strings with commas into records, INPUT# them back
20 OPEN "R",#1,"WQ.DAT",40
30 FIELD #1,40 AS R$
40 FOR I=1 TO 3: READ A$,B$,N
50 WRITE #1,A$,B$,N: PUT #1,I: NEXT
60 DATA "Smith, John","12 Elm, Apt 3",5,"O'Hara","",-2.5,"Lee","x,y,z",1E10
70 FOR I=1 TO 3: GET #1,I
80 INPUT #1,X$,Y$,M
90 PRINT "[";X$;"] [";Y$;"]";M
100 NEXT: CLOSE
