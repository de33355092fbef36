10 REM address book in a random file
20 OPEN "R",#1,"ADDR.DAT",64
30 FIELD #1,20 AS NM$,30 AS ST$,12 AS PH$,2 AS AG$
40 N=0
50 READ A$: IF A$="*" THEN 110
60 READ B$,C$,D%
70 N=N+1
80 LSET NM$=A$: LSET ST$=B$: LSET PH$=C$: LSET AG$=MKI$(D%)
90 PUT #1,N
100 GOTO 50
110 PRINT N;"entries written, file has";LOF(1);"records"
120 PRINT
130 FOR I=N TO 1 STEP -1
140 GET #1,I
150 PRINT USING "## \                  \ \          \ ###";I;NM$;PH$;CVI(AG$)
160 NEXT
170 REM look one up
180 T$="Baker": FOR I=1 TO N: GET #1,I
190 IF LEFT$(NM$,LEN(T$))=T$ THEN PRINT "Found ";T$;" at";I;": ";ST$
200 NEXT
210 CLOSE
220 DATA "Adams, Ann","12 Elm St","555-0101",31
230 DATA "Baker, Bob","9 Oak Ave, Apt 4","555-0199",45
240 DATA "Cruz, Carmen","1 Main","555-4000",27
250 DATA *
