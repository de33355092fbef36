10 REM & fields between number fields, and a literal text tail
20 FOR I=1 TO 3
30 READ N$,Q,P
40 PRINT USING "& x## at $#.## each -> $$##.## total";N$;Q;P;Q*P
50 NEXT
60 DATA Pens,12,0.25,Notebooks,3,1.99,Glue,1,0.5
