10 REM CHAIN passing an array and a count through COMMON
20 DIM S(5)
30 COMMON S(),N
40 N=5
50 FOR I=1 TO N:S(I)=I*I:NEXT
60 PRINT "sending";N;"squares"
70 CHAIN "SUMUP"
