10 REM random-access inventory: part number, name, quantity, price
20 OPEN "R",#1,"INV.DAT",32
30 FIELD #1,2 AS P$,20 AS N$,2 AS Q$,4 AS C$,4 AS D$
40 FOR I=1 TO 5
50 READ PN%,NM$,QT%,PR!
60 LSET P$=MKI$(PN%):LSET N$=NM$:LSET Q$=MKI$(QT%):LSET C$=MKS$(PR!)
70 LSET D$="ok"
80 PUT #1,I
90 NEXT I
100 DATA 101,Bolt,500,.05,102,Nut,750,.03,205,Washer,1200,.01
110 DATA 310,Bracket long name here ok,40,2.75,400,Gear,12,19.95
120 PRINT "LOF=";LOF(1)
130 FOR I=5 TO 1 STEP -1
140 GET #1,I
150 T=CVI(Q$)*CVS(C$)
160 PRINT CVI(P$);N$;CVI(Q$);CVS(C$);T;"[";D$;"]"
170 NEXT I
180 GET #1,2:LSET Q$=MKI$(CVI(Q$)-50):PUT #1,2
190 GET #1,2:PRINT "now";CVI(Q$);"of ";N$
200 CLOSE #1
210 KILL "INV.DAT"
