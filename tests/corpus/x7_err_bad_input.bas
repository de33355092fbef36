10 REM input checked with a trap on VAL
20 ON ERROR GOTO 200
30 INPUT "Amount";A$
40 A=VAL(A$)
50 IF A<=0 THEN PRINT "Must be positive": GOTO 30
60 PRINT USING "You owe $$#,###.##";A*1.07
70 INPUT "Divide by";D
80 PRINT A/D
90 END
200 PRINT "Error";ERR;"in";ERL
210 RESUME 70
