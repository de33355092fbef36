10 REM a quiz that asks again on a wrong answer, DATA read with RESTORE
20 RESTORE 200
30 READ N
40 FOR I=1 TO N
50 READ Q$,A
60 T=0
70 T=T+1: PRINT Q$;: INPUT R
80 IF R<>A AND T<2 THEN PRINT "Try again": GOTO 70
90 IF R=A THEN PRINT "Yes" ELSE PRINT "It was";A
100 NEXT
110 END
200 DATA 3
210 DATA "7 times 8",56,"100 less 37",63,"2 to the 10th",1024
