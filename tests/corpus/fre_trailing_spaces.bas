10 PRINT FRE(0)           
