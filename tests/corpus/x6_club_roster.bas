10 REM club roster: random file keyed by member number
20 OPEN "R",#1,"CLUB.DAT",32
30 FIELD #1,2 AS NO$,22 AS NM$,8 AS DU$
40 READ N
50 IF N=0 THEN 100
60 READ NN$,DUES#
70 LSET NO$=MKI$(N): LSET NM$=NN$: LSET DU$=MKD$(DUES#)
80 PUT #1,N
90 GOTO 40
100 INPUT "Member number";M
110 IF M=0 THEN 200
120 IF M>LOF(1)*4 THEN PRINT "No such member": GOTO 100
130 GET #1,M
140 IF CVI(NO$)<>M THEN PRINT "Empty slot";M: GOTO 100
150 PRINT USING "#### \                    \ $$,###.##";CVI(NO$);NM$;CVD(DU$)
160 GOTO 100
200 CLOSE: PRINT "Bye"
300 DATA 3,"Adams, Sam",25.5,7,"Baker",100,1,"Cole, Nat King",12.25,0
