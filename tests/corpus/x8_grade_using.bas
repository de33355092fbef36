10 REM grade book report with PRINT USING
20 DIM N$(6),S(6,3)
30 FOR I=1 TO 6:READ N$(I):FOR J=1 TO 3:READ S(I,J):NEXT J,I
40 DATA "Anderson",88,92.5,79,"Bo",100,100,99.5,"Christiansen-Long",55,61,48
50 DATA "Dee",70,70,70,"Ek",0,45.25,90,"Fong",99.99,85,77
60 PRINT "NAME        T1    T2    T3    AVG  GRADE"
70 F$="\        \ ###.# ###.# ###.# ###.##  !"
80 FOR I=1 TO 6
90 A=(S(I,1)+S(I,2)+S(I,3))/3
100 G$="FDCBA":K=INT(A/10)-4:IF K<1 THEN K=1
110 IF K>5 THEN K=5
120 PRINT USING F$;N$(I);S(I,1);S(I,2);S(I,3);A;MID$(G$,K,1)
130 T=T+A
140 NEXT
150 PRINT USING "Class average: ##.###";T/6
160 PRINT USING "Scaled: ##.##^^^^  and  +###  and ###-";T;-T/6;-T/6
170 PRINT USING "Top: &, ranked !";N$(2);"first"
