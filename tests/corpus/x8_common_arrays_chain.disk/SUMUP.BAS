10 DIM S(5)
20 COMMON S(),N
30 T=0:FOR I=1 TO N:T=T+S(I):NEXT
40 PRINT "sum of";N;"squares";T
