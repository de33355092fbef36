10 REM mailing labels from DATA, two across
20 DIM L$(4,3)
30 N=0
40 READ A$: IF A$="" THEN 80
50 N=N+1: L$(N,1)=A$: READ L$(N,2),L$(N,3)
60 GOTO 40
80 FOR I=1 TO N STEP 2
90 FOR J=1 TO 3
100 PRINT L$(I,J);TAB(30);L$(I+1,J)
110 NEXT: PRINT
120 NEXT
130 DATA "Mr. A. Jones","12 High St.","Town, ST 12345"
140 DATA "Ms. B. Smith","Box 7","City, ST 54321"
150 DATA "Dr. C. Wu","1 Long Road Name","Village"
160 DATA ""
