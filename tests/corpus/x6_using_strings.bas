10 A$="Washington": B$="Jo"
20 PRINT USING "!";A$
30 PRINT USING "! !";A$;B$
40 PRINT USING "\  \|";A$;B$
50 PRINT USING "&-&";A$;B$
60 PRINT USING "Name: \        \ end";B$
70 PRINT USING "\\";A$
80 PRINT USING "!.!.";"George";"Washington"
90 PRINT USING "[&]";""
