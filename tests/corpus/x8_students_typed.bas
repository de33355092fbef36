10 REM type in students, save them, then print a sorted report
20 DIM N$(10),G(10)
30 N=0
40 INPUT "Name (blank to stop)";A$
50 IF A$="" THEN 100
60 INPUT "Grade";G
70 N=N+1:N$(N)=A$:G(N)=G
80 IF N<10 THEN 40
100 OPEN "O",#1,"STU.DAT"
110 FOR I=1 TO N:WRITE #1,N$(I),G(I):NEXT:CLOSE
120 ERASE N$,G:DIM N$(10),G(10)
130 OPEN "I",#1,"STU.DAT":M=0
140 WHILE NOT EOF(1):M=M+1:INPUT #1,N$(M),G(M):WEND:CLOSE
150 FOR I=1 TO M-1:FOR J=I+1 TO M
160 IF G(J)>G(I) THEN SWAP G(I),G(J):SWAP N$(I),N$(J)
170 NEXT J,I
180 FOR I=1 TO M:PRINT USING "## \        \ ###";I;N$(I);G(I):NEXT
190 KILL "STU.DAT"
