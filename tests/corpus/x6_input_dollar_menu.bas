10 PRINT "Select A, B or C: ";
20 C$=INPUT$(1)
30 PRINT C$
40 IF INSTR("ABCabc",C$)=0 THEN PRINT "bad key": GOTO 10
50 PRINT "You chose ";C$
