10 rem lower case listing
20 for i = 1 to 3: print i;: next i: print
30 a$ = "mixed Case": print a$; len(a$)
40 if a$ <> "" then print "yes" else print "no"
50 x = sqr(16) + abs(-2): print x
60 gosub 100: end
100 print "sub": return
