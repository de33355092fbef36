10 PRINT SQR(-0)
20 PRINT -0 ^ 0; 0 ^ 0; 0 ^ -1
