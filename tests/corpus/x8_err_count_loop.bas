10 REM a loop that meets an error each pass, counted by the handler
20 ON ERROR GOTO 100
30 FOR I=1 TO 50
40 A=I MOD 7:B=100/A
50 S=S+B
60 NEXT
70 PRINT "errors";E;"sum";S
80 PRINT USING "##.####";S/50
90 END
100 E=E+1:RESUME NEXT
