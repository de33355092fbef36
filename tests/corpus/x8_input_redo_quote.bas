10 REM strings with quotes in odd places at INPUT
20 FOR I=1 TO 4
30 INPUT "Two strings";A$,B$
40 PRINT "[";A$;"] [";B$;"]"
50 NEXT
