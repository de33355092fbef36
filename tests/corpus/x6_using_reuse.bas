10 F$="### "
20 PRINT USING F$;1;2;3;4;5
30 PRINT USING "(##)";10;20;30;
40 PRINT "tail"
50 PRINT USING "##.#,";1.25;2.35;3.45
60 F$="Qty ### at $#.## = $$###.##"
70 FOR I=1 TO 3: READ Q,P: PRINT USING F$;Q;P;Q*P: NEXT
80 DATA 2,1.5,10,0.99,100,9.995
90 PRINT USING "& is ###";"x";1;"y";2
