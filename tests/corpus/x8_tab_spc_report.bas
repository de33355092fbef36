10 REM a table laid out with TAB and SPC, including backward TABs
20 PRINT "ITEM";TAB(12);"QTY";TAB(20);"PRICE"
30 FOR I=1 TO 4
40 READ N$,Q,P
50 PRINT N$;TAB(12);Q;TAB(20);P;SPC(3);"*"
60 NEXT
70 DATA Apple,3,.5,Banana split,12,2.25,Cherries in a long name,100,10,Date,0,0
80 PRINT "abcdef";TAB(3);"X"
90 PRINT TAB(0);"zero";TAB(-5);"neg"
100 PRINT SPC(0);"s0";SPC(-1);"s-1";SPC(300);"big"
110 PRINT TAB(79);"edge";TAB(81);"over"
