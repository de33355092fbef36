10 REM invoice with **$, $$, commas and trailing minus
20 FOR I=1 TO 6
30 READ D$,Q,P
40 A=Q*P:T=T+A
50 PRINT USING "\            \ ### @ $$##.## = **$##,###.##";D$;Q;P;A
60 NEXT
70 DATA Widget,3,4.5,Gizmo large,12,19.99,Refund,1,-25
80 DATA Bulk order,1000,9.95,Tiny,1,.004,Huge,500,999.99
90 PRINT USING "TOTAL **$##,###.##-";T
100 PRINT USING "CREDIT ##,###.##-";-T
110 PRINT USING "Pct +##.#% of +##.#%";12.34;-5
120 PRINT USING "**##.##";-1.5;12345.678
130 PRINT USING "$$###";-9;99999
