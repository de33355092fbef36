10 REM empty answers to INPUT
20 INPUT "Number";N: PRINT "N=";N
30 INPUT "Text";T$: PRINT "T$=[";T$;"]"
40 INPUT "Pair";A,B: PRINT A;B
50 LINE INPUT "Line: ";L$: PRINT "[";L$;"]";LEN(L$)
