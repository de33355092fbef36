10 REM a payroll report written with PRINT # USING, then listed
20 OPEN "O",#1,"PAY.TXT"
30 PRINT #1,"EMPLOYEE       HOURS    RATE      PAY"
40 FOR I=1 TO 4
50 READ N$,H,R
60 P=H*R:IF H>40 THEN P=P+(H-40)*R*.5
70 PRINT #1,USING "\            \ ###.# ##.## $$#,###.##";N$;H;R;P
80 T=T+P
90 NEXT
100 PRINT #1,USING "TOTAL                        $$##,###.##";T
110 DATA "Jones, A.",40,12.5,"Kowalski, B.",45.5,15,"Li",10,8.25,"Montgomery-Smythe",60,22
120 CLOSE
130 OPEN "I",#1,"PAY.TXT"
140 WHILE NOT EOF(1):LINE INPUT #1,L$:PRINT L$:WEND
150 CLOSE:KILL "PAY.TXT"
