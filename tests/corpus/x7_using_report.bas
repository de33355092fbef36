10 REM a sales report with PRINT USING
20 F$="\        \ ####  ###.##  #####.##"
30 PRINT "Item        Qty   Price     Total"
40 T=0
50 FOR I=1 TO 6
60 READ N$,Q,P
70 PRINT USING F$;N$;Q;P;Q*P
80 T=T+Q*P
90 NEXT
100 PRINT USING "Grand total:           ######.##";T
110 PRINT USING "Average:               ######.##";T/6
120 DATA Apples,120,.35,Pears,80,.5,"Melons, big",4,2.99
130 DATA Kiwi,1000,.09,Figs,0,1.25,Durian,1,99999.9
