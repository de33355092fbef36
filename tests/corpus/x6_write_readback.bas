10 OPEN "O",#1,"W.TXT"
20 WRITE #1,"Doe, Jane",25,"say ""hi""",-1.5E-5
30 WRITE #1,1E20,"",3
40 PRINT #1,"plain, text";",";"more"
50 CLOSE
60 OPEN "I",#1,"W.TXT"
70 LINE INPUT #1,A$: PRINT A$
80 LINE INPUT #1,A$: PRINT A$
90 LINE INPUT #1,A$: PRINT A$
100 CLOSE
110 OPEN "I",#1,"W.TXT"
120 INPUT #1,A$,B,C$
130 PRINT "[";A$;"]";B;"[";C$;"]"
140 INPUT #1,D,E,F$,G
150 PRINT D;E;"[";F$;"]";G
160 INPUT #1,H$,I$: PRINT "[";H$;"][";I$;"]"
170 CLOSE
