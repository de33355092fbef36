10 REM PRINT # with commas and semicolons, read back with INPUT # and LINE INPUT #
20 OPEN "O",#1,"Z.DAT"
30 PRINT #1,1,2,3
40 PRINT #1,"a","b";"c"
50 PRINT #1,-1.5;2.25;"x y"
60 PRINT #1,"comma,inside";"semi;inside"
70 CLOSE
80 OPEN "I",#1,"Z.DAT"
90 FOR I=1 TO 4:LINE INPUT #1,L$:PRINT LEN(L$);"[";L$;"]":NEXT
100 CLOSE
110 OPEN "I",#1,"Z.DAT"
120 INPUT #1,A,B,C:PRINT A+B+C
130 INPUT #1,P$,Q$:PRINT "[";P$;"][";Q$;"]"
140 INPUT #1,X,Y,Z$:PRINT X*Y;Z$
150 INPUT #1,R$,S$:PRINT "[";R$;"][";S$;"]"
160 PRINT EOF(1)
170 CLOSE:KILL "Z.DAT"
