10 REM WORD WRAP A PARAGRAPH AT 30 COLUMNS
20 W=30
30 P$="":READ A$
40 IF A$="END" THEN 70
50 P$=P$+A$+" ":READ A$
60 GOTO 40
70 L$=""
80 IF LEN(P$)=0 THEN 160
90 SP=INSTR(P$," ")
100 WD$=LEFT$(P$,SP-1):P$=MID$(P$,SP+1)
110 IF LEN(L$)+LEN(WD$)+1>W THEN PRINT L$;TAB(W+1);"|":L$=""
120 IF L$="" THEN L$=WD$ ELSE L$=L$+" "+WD$
130 GOTO 80
160 IF L$<>"" THEN PRINT L$;TAB(W+1);"|"
170 DATA "It was the best of times, it was the worst of times,"
180 DATA "it was the age of wisdom, it was the age of foolishness,"
190 DATA "it was the epoch of belief.",END
