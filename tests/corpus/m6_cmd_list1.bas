10 rem lower case line
20 ? "q";a$ : x=1e3+.5e-1+1d2+007+&h1f+2.50
30 IF X THEN PRINT "Y" ELSE PRINT "N" ' a comment
40 DATA abc, "De f" , 1.50
50 a#=1.5#: b!=2!: c%=3%: d=123456789: e=1.23456789
60 LIST
70 PRINT "AFTER"
