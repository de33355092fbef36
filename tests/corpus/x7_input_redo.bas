10 REM INPUT with wrong answers
20 INPUT "Two numbers";A,B
30 PRINT "Sum";A+B
40 INPUT "A name and a number";N$,X
50 PRINT N$;X
60 INPUT X%
70 PRINT X%
