10 FOR I=1 TO 4
20 INPUT "Last, first";L$
30 PRINT "<";L$;">";LEN(L$)
40 NEXT
