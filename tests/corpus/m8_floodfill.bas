10 REM RECURSIVE FLOOD FILL OF A PICTURE, UNTIL MEMORY RUNS OUT
20 DIM G$(12)
30 FOR I=1 TO 12:READ G$(I):NEXT
40 DATA "##############","#     #      #","#     #      #","#   ###      #","#            #","#            #"
50 DATA "#            #","#            #","#            #","#            #","#            #","##############"
60 R=2:C=2:D=0:MX=0
70 GOSUB 200
80 FOR I=1 TO 12:PRINT G$(I):NEXT
90 PRINT "DEEPEST";MX
100 END
200 IF MID$(G$(R),C,1)<>" " THEN RETURN
210 MID$(G$(R),C,1)=".":D=D+1:IF D>MX THEN MX=D
220 C=C+1:GOSUB 200:C=C-1
230 R=R+1:GOSUB 200:R=R-1
240 C=C-1:GOSUB 200:C=C+1
250 R=R-1:GOSUB 200:R=R+1
260 D=D-1:RETURN
