10 REM formats chosen at run time from a table
20 DIM F$(4)
30 F$(1)="##":F$(2)="##.#":F$(3)="+#.##^^^^":F$(4)="$$,###.##"
40 FOR I=1 TO 4
50 FOR J=1 TO 3
60 READ X
70 PRINT USING F$(I);X;
80 PRINT " ";
90 NEXT J
100 PRINT
110 RESTORE
120 NEXT I
130 DATA 3.14159,-27.5,1234.5
