10 REM STRING COMPARISONS
20 DATA "ABC","ABD","AB","ABC ","abc",""
30 DIM S$(5)
40 FOR I=0 TO 5:READ S$(I):NEXT I
50 FOR I=0 TO 4
60 A$=S$(I):B$=S$(I+1)
70 PRINT "[";A$;"] [";B$;"]";A$<B$;A$=B$;A$>B$
80 NEXT I
90 PRINT "A"<"a";"Z"<"a";" "<"0"
100 END
