10 REM monthly sales report
20 PRINT "Month      Units     Amount"
30 T=0: U=0
40 FOR M=1 TO 6
50 READ M$,N%,A
60 PRINT USING "\       \ #####  $$##,###.##";M$;N%;A
70 T=T+A: U=U+N%
80 NEXT
90 PRINT STRING$(30,"-")
100 PRINT USING "Total     #####  $$##,###.##";U;T
110 PRINT USING "Average   ##.##  **$#,###.##";U/6;T/6
120 DATA January,120,1523.5,February,98,987.654,March,0,0
130 DATA April,1500,12345.678,May,7,-45.2,June,33333,99999.995
