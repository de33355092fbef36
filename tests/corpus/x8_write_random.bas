10 REM WRITE # and PRINT # into random records, read with FIELD
20 OPEN "R",#1,"WR.DAT",20
30 FIELD #1,20 AS R$
40 WRITE #1,"ab",12
50 PUT #1,1
60 PRINT #1,"cd";34
70 PUT #1,2
80 FOR I=1 TO 2:GET #1,I:PRINT "[";R$;"]":NEXT
90 CLOSE:KILL "WR.DAT"
