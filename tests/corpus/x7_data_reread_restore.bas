10 REM a table read twice with RESTORE, a lookup
20 FOR K=1 TO 3
30 READ T$
40 RESTORE 100
50 READ C$,P: IF C$<>T$ AND C$<>"END" THEN 50
60 IF C$="END" THEN PRINT T$;" not found" ELSE PRINT T$;" costs";P
70 RESTORE 90
80 FOR J=1 TO K: READ T$: NEXT
85 NEXT K
90 DATA apple,kiwi,plum
100 DATA pear,.5,apple,.3,plum,.45,END,0
