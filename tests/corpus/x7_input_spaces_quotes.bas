10 REM spaces and quotes in typed answers
20 FOR I=1 TO 4
30 INPUT "Name";N$
40 PRINT "[";N$;"]";LEN(N$)
50 NEXT
