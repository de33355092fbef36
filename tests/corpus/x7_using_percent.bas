10 REM a percentage table
20 DIM V(5): T=0
30 FOR I=1 TO 5: READ N$(I),V(I): T=T+V(I): NEXT
40 FOR I=1 TO 5
50 P=V(I)/T*100
60 PRINT USING "\       \ ####  ##.#% ";N$(I);V(I);P;
70 PRINT STRING$(INT(P/5+.5),"=")
80 NEXT
90 PRINT USING "Total    ####  ###.#%";T;100
100 DATA North,120,South,45,East,300,West,0,Centre,35
