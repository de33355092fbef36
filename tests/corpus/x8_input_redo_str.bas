10 REM numbers where strings go are fine; strings where numbers go redo
20 INPUT "name,age";N$,A
30 PRINT N$;A
40 INPUT "age,name";A,N$
50 PRINT A;N$
60 INPUT "two nums";P,Q
70 PRINT P;Q
