10 REM PALINDROME CHECKER, LETTERS ONLY
20 FOR T=1 TO 6
30 READ S$
40 C$=""
50 FOR I=1 TO LEN(S$)
60 X$=MID$(S$,I,1)
70 IF X$>="a" AND X$<="z" THEN X$=CHR$(ASC(X$)-32)
80 IF X$>="A" AND X$<="Z" THEN C$=C$+X$
90 NEXT I
100 R$=""
110 FOR I=LEN(C$) TO 1 STEP -1:R$=R$+MID$(C$,I,1):NEXT
120 PRINT CHR$(34);S$;CHR$(34);
130 IF R$=C$ THEN PRINT " IS A PALINDROME" ELSE PRINT " IS NOT (";R$;")"
140 NEXT T
150 DATA "A man, a plan, a canal: Panama",Racecar,HELLO
160 DATA "Was it a car or a cat I saw?",1983,"No lemon, no melon"
