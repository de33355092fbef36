10 REM PRINT# into a 128-byte default record, past 80 columns
20 OPEN "R",#1,"DL.DAT"
30 FIELD #1,128 AS R$
40 LSET R$=""
50 FOR I=1 TO 11: PRINT #1,"123456789";: NEXT
60 PRINT #1,"end";
70 PRINT INSTR(R$,"end");ASC(MID$(R$,100,1))
80 CLOSE
