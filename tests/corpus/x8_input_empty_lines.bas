10 REM empty typed lines at INPUT: numbers become 0, strings empty
20 INPUT "Your name";N$
30 PRINT "hello [";N$;"]";LEN(N$)
40 INPUT "Your age";A
50 PRINT "age";A
60 INPUT "Two";X,Y
70 PRINT X;Y
80 INPUT "String and number";S$,V
90 PRINT "[";S$;"]";V
