10 for i=1 to 3: print i;: next i: print
20 a$="mixed Case": print a$;len(a$)
30 if a$ <> "" then print "nonempty"
40 x = 5 : y=x=>5: z=x=<4: w=x><5: print y;z;w
50 print 1e3;1E+3;.5e-1;1d2
60 ? "QUESTION MARK PRINT"
70 print "A" ' COMMENT
80 PRINT "B" :REM REMARK: PRINT "C"
