10 REM student marks in a random file, updated in place
20 OPEN "R",#1,"MARKS.DAT",18
30 FIELD #1,12 AS N$,2 AS M1$,2 AS M2$,2 AS M3$
40 FOR I=1 TO 3: READ A$,X,Y,Z
50 LSET N$=A$: LSET M1$=MKI$(X): LSET M2$=MKI$(Y): LSET M3$=MKI$(Z): PUT #1,I: NEXT
60 DATA Ann,70,80,90,Ben,55,65,0,Cal,100,99,98
70 GET #1,2: LSET M3$=MKI$(75): PUT #1,2
80 FOR I=1 TO 3: GET #1,I
90 T=CVI(M1$)+CVI(M2$)+CVI(M3$)
100 PRINT USING "\          \ ### ### ### avg ###.#";N$;CVI(M1$);CVI(M2$);CVI(M3$);T/3
110 NEXT: CLOSE
