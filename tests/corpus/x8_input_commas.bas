10 REM INPUT of names with commas: quoted, unquoted, too many
20 FOR I=1 TO 4
30 INPUT "Name, age";N$,A
40 PRINT "name=[";N$;"] age=";A
50 NEXT
60 INPUT "City";C$
70 PRINT "city=[";C$;"]"
