10 REM an error at INPUT's number conversion is trapped like others
20 ON ERROR GOTO 200
30 INPUT "Dividend, divisor";A,B
40 PRINT A;"/";B;"=";A/B
50 IF B<>0 THEN 30
60 END
200 IF ERR=11 THEN PRINT "can't divide by zero":RESUME 30
210 IF ERR=6 THEN PRINT "too big":RESUME 30
220 PRINT "ERR";ERR:END
