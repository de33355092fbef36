10 COMMON N$
20 PRINT "part 2 reads ";N$
30 OPEN "I",#1,N$
40 LINE INPUT #1,A$: PRINT "[";A$;"]"
50 CLOSE
60 OPEN "A",#2,N$
