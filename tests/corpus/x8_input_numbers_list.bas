10 REM reading a list of typed numbers until a zero, with sum and mean
20 N=0:S=0
30 INPUT "Number (0 ends)";X
40 IF X=0 THEN 70
50 N=N+1:S=S+X
60 GOTO 30
70 IF N=0 THEN PRINT "none":END
80 PRINT N;"numbers, sum";S;"mean";S/N
90 PRINT USING "mean to 2 places: ###.##";S/N
