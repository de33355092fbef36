10 REM loan payments
20 READ P,R,N
30 I=R/1200
40 M=P*I/(1-(1+I)^(-N))
50 PRINT USING "Loan $$##,###.## at ##.##% for ### months: $$#,###.## a month";P;R;N;M
60 B=P
70 FOR K=1 TO 3
80 IN=B*I: B=B+IN-M
90 PRINT USING "### interest ####.## balance ##,###.##";K;IN;B
100 NEXT
110 DATA 10000,7.5,36
