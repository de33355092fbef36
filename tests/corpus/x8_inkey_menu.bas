10 REM INPUT$(1) menu: one key at a time, no Enter shown
20 PRINT "A)dd S)ubtract Q)uit"
30 T=10
40 K$=INPUT$(1)
50 IF K$="A" OR K$="a" THEN T=T+1:PRINT "+1 ->";T
60 IF K$="S" OR K$="s" THEN T=T-1:PRINT "-1 ->";T
70 IF K$=CHR$(13) THEN PRINT "(enter)"
80 IF K$="Q" OR K$="q" THEN 100
90 GOTO 40
100 PRINT "total";T
