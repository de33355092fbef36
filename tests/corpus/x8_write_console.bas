10 REM WRITE to the console: quotes, commas, number forms
20 WRITE "plain",1,-2.5,1E+20,.001
30 WRITE
40 A$="with ""quotes""":WRITE A$,LEN(A$)
50 WRITE 1/3,2/3#,32767%,-32768
60 WRITE "a";"b";3;4
70 X=5:WRITE X*2,STR$(X),CHR$(65)
