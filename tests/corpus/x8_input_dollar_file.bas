10 REM INPUT$ from a file: count the characters of each kind
20 OPEN "O",#1,"C.DAT"
30 PRINT #1,"Hello, World 123"
40 PRINT #1,"second line!"
50 CLOSE
60 OPEN "I",#1,"C.DAT"
70 L=0:D=0:O=0
80 WHILE NOT EOF(1)
90 C$=INPUT$(1,1)
100 IF C$>="A" AND C$<="Z" OR C$>="a" AND C$<="z" THEN L=L+1 ELSE IF C$>="0" AND C$<="9" THEN D=D+1 ELSE O=O+1
110 WEND
120 PRINT "letters";L;"digits";D;"other";O
130 CLOSE
140 OPEN "I",#1,"C.DAT":A$=INPUT$(5,#1):B$=INPUT$(20,#1):CLOSE
150 PRINT "[";A$;"]";LEN(B$)
160 KILL "C.DAT"
