10 REM a payroll report with TAB and PRINT USING
20 PRINT "Employee";TAB(16);"Hours";TAB(24);"Rate";TAB(33);"Pay"
30 FOR I=1 TO 4
40 READ N$,H,R
50 P=H*R: IF H>40 THEN P=P+(H-40)*R*.5
60 PRINT N$;TAB(15);: PRINT USING "###.# ##.## ####.##";H;R;P
70 T=T+P
80 NEXT
90 PRINT TAB(29);"--------"
100 PRINT TAB(27);: PRINT USING "$$####.##";T
110 DATA "Ames, A.",40,12.5,"Brook, B.",45.5,10,"Cole, C.",12,22.75,"Dunn",0,9
