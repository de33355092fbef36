10 REM field variables after CLOSE, and LSET of a plain variable
20 OPEN "R",#1,"FC.DAT",8
30 FIELD #1,8 AS F$
40 LSET F$="abcdefgh":PUT #1,1
50 G$=F$
60 CLOSE #1
70 PRINT "G$=[";G$;"]"
80 PRINT "F$ len";LEN(F$)
90 H$="12345":LSET H$="xy":PRINT "[";H$;"]"
100 RSET H$="z":PRINT "[";H$;"]"
110 OPEN "R",#1,"FC.DAT",8:FIELD #1,8 AS F$:GET #1,1:PRINT F$:CLOSE
120 KILL "FC.DAT"
