10 REM numbers of each type PRINTed into a record with semicolons
20 OPEN "R",#1,"PS.DAT",48
30 FIELD #1,48 AS R$
40 LSET R$=""
50 A%=-7: B!=1/3: C#=1/3#
60 PRINT #1,A%;B!;C#;"end";
70 PRINT "[";R$;"]"
80 CLOSE
