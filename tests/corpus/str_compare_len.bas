10 PRINT "A"<"AB";"B">"AB";"abc"<"ABC";" "<"A"
20 A$="HELLO":B$=LEFT$(A$,3)+"LO"
30 PRINT A$=B$;A$<>B$
