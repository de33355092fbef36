10 A%=ABS(B%)
