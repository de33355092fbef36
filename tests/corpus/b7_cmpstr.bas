10 REM STRING COMPARISONS
20 DATA "A","a","AB","A ","","Z","10","9"
30 DIM S$(8)
40 FOR I=1 TO 8:READ S$(I):NEXT
50 FOR I=1 TO 7
60 PRINT "'";S$(I);"' '";S$(I+1);"'";S$(I)<S$(I+1);S$(I)=S$(I+1);S$(I)>S$(I+1)
70 NEXT I
80 END
