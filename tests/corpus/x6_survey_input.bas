10 REM survey with yes/no answers and counts
20 Y=0: N=0
30 FOR Q=1 TO 4
40 PRINT "Question";Q;
50 INPUT "(Y/N)";A$
60 A$=LEFT$(A$,1)
70 IF A$="Y" OR A$="y" THEN Y=Y+1: GOTO 100
80 IF A$="N" OR A$="n" THEN N=N+1: GOTO 100
90 PRINT "Please answer Y or N": GOTO 40
100 NEXT
110 PRINT "Yes:";Y;"No:";N
