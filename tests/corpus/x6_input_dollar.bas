10 PRINT "Press three keys"
20 A$=INPUT$(3)
30 PRINT "Got [";A$;"]";LEN(A$)
40 B$=INPUT$(1)
50 PRINT ASC(B$)
60 K$=INKEY$
70 PRINT "inkey len";LEN(K$)
