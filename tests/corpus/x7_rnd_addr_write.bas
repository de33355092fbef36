10 REM address book: WRITE# records into a random file, INPUT# them back
20 OPEN "R",#1,"AB.DAT",64
30 FIELD #1,64 AS R$
40 N=0
50 READ NM$,CITY$,AGE: IF NM$="*" THEN 90
60 N=N+1: WRITE #1,NM$,CITY$,AGE: PUT #1,N
70 GOTO 50
80 DATA "Hall, Ann","Leeds",34,"Ng, Bo","Hull, East",61,"Roe","York",7,*,"",0
90 PRINT N;"records"
100 FOR I=N TO 1 STEP -1
110 GET #1,I: INPUT #1,A$,B$,C
120 PRINT USING "## \        \ \          \ ###";I;A$;B$;C
130 NEXT
140 CLOSE
