10 REM WRITE# of each type, read back with LINE INPUT#
20 OPEN "O",#1,"WT.TXT"
30 A%=-5: B!=1.5E-7: C#=1/3#: D$="q""uote"
40 WRITE #1,A%,B!,C#,D$
50 WRITE #1,
60 WRITE #1,"",0,"x"
70 CLOSE
80 OPEN "I",#1,"WT.TXT"
90 WHILE NOT EOF(1): LINE INPUT #1,L$: PRINT LEN(L$);"[";L$;"]": WEND
100 CLOSE
