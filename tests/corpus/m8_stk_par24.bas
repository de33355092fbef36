10 ON ERROR GOTO 900
20 A=1:B=1:C=1:D=1:E=1:F=1:G=1:H=1:I=1:A%=1:B%=1:A#=1:B#=1:A$="A":DIM Z(3):Z(1)=1
30 DEF FNF(Q)=Q
40 GOSUB 100
100 N=N+1
110 X=((((((((((((((((((((((((A))))))))))))))))))))))))
120 GOSUB 100
900 PRINT N;ERR;ERL:END
