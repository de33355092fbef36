10 PRINT "[";SPACE$(5);"]"
20 PRINT "[";STRING$(3,"AB");"]";"[";STRING$(0,65);"]"
30 PRINT LEFT$("ABC",0);"|";RIGHT$("ABC",10);"|";MID$("ABC",5);"|"
