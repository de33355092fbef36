10 REM a long string at width 30
20 WIDTH 30
30 A$="The quick brown fox jumps over the lazy dog, again and again."
40 PRINT A$
50 PRINT "start ";A$
60 PRINT LEFT$(A$,29)
70 PRINT LEFT$(A$,30)
80 PRINT LEFT$(A$,31)
90 PRINT "x";TAB(29);"y";"z"
