10 REM STRING COMPARISON RULES
20 DATA "A","a","AB","A ","ZZ","Z","","0","10","9"
30 FOR I=1 TO 5:READ X$,Y$
40 PRINT "'";X$;"' VS '";Y$;"':";X$<Y$;X$=Y$;X$>Y$
50 NEXT
60 PRINT "10"<"9";VAL("10")<VAL("9")
70 END
