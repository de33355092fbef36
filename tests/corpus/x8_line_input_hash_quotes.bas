10 REM LINE INPUT # keeps quotes and commas; INPUT # splits the same line
20 OPEN "O",#1,"LQ.DAT"
30 PRINT #1,CHR$(34);"Smith, J";CHR$(34);",42,";CHR$(34);"x";CHR$(34)
40 PRINT #1,"a,b,c"
50 CLOSE
60 OPEN "I",#1,"LQ.DAT"
70 LINE INPUT #1,A$:PRINT "[";A$;"]";LEN(A$)
80 LINE INPUT #1,A$:PRINT "[";A$;"]"
90 CLOSE
100 OPEN "I",#1,"LQ.DAT"
110 INPUT #1,N$,A,X$:PRINT "[";N$;"]";A;"[";X$;"]"
120 INPUT #1,P$,Q$,R$:PRINT P$;Q$;R$
130 CLOSE:KILL "LQ.DAT"
