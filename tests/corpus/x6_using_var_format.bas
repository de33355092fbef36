10 FOR W=1 TO 6
20 F$=STRING$(W,"#")+".##"
30 PRINT F$;TAB(12);
40 PRINT USING F$;3.14159*10^(W-1)
50 NEXT
60 F$="\"+SPACE$(3)+"\": PRINT USING F$;"truncated text"
