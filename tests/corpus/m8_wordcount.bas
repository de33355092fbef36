10 REM WORDS, LONGEST WORD AND AVERAGE LENGTH
20 NW=0:TL=0:L$=""
30 READ S$:IF S$="*" THEN 150
40 S$=S$+" ":W$=""
50 FOR I=1 TO LEN(S$)
60 C$=MID$(S$,I,1)
70 IF C$=" " OR C$="," OR C$="." THEN GOSUB 200 ELSE W$=W$+C$
80 NEXT I
90 GOTO 30
150 PRINT "WORDS:";NW
160 PRINT "LONGEST: ";L$;" (";LEN(L$);"LETTERS)"
170 PRINT USING "AVERAGE LENGTH ##.##";TL/NW
180 END
200 IF W$="" THEN RETURN
210 NW=NW+1:TL=TL+LEN(W$)
220 IF LEN(W$)>LEN(L$) THEN L$=W$
230 W$="":RETURN
300 DATA "Four score and seven years ago, our fathers brought forth"
310 DATA "on this continent a new nation.",*
