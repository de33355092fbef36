10 REM GAME OF LIFE 8X8, 4 GENERATIONS
20 DIM G%(9,9),H%(9,9)
30 FOR I=1 TO 8:READ R$
40 FOR J=1 TO 8:G%(I,J)=-(MID$(R$,J,1)="*"):NEXT J,I
50 DATA "........","..*.....","...*....",".***....","........","........","......**","......**"
60 FOR GEN=1 TO 4
70 PRINT "GENERATION";GEN
80 FOR I=1 TO 8:L$="":FOR J=1 TO 8
90 IF G%(I,J) THEN L$=L$+"*" ELSE L$=L$+"."
100 NEXT J:PRINT L$:NEXT I
110 FOR I=1 TO 8:FOR J=1 TO 8
120 N%=G%(I-1,J-1)+G%(I-1,J)+G%(I-1,J+1)+G%(I,J-1)+G%(I,J+1)+G%(I+1,J-1)+G%(I+1,J)+G%(I+1,J+1)
130 H%(I,J)=(N%=3) OR (G%(I,J) AND N%=2)
140 NEXT J,I
150 FOR I=1 TO 8:FOR J=1 TO 8:G%(I,J)=-H%(I,J):NEXT J,I
160 NEXT GEN
170 PRINT H%(3,3);G%(3,3)
