10 INPUT "Loan amount";P
20 INPUT "Rate % per year";R
30 INPUT "Years";Y
40 M=Y*12: I=R/1200
50 PAY=P*I/(1-(1+I)^(-M))
60 PRINT USING "Payment: $$#,###.## for ### months";PAY;M
70 B=P
80 FOR K=1 TO 3
90 IN=B*I: B=B-(PAY-IN)
100 PRINT USING "## interest ###.## balance ##,###.##";K;IN;B
110 NEXT
