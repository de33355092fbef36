10 REM string fields of PRINT USING
20 N$(1)="Washington": N$(2)="Li": N$(3)=""
30 FOR I=1 TO 3
40 PRINT USING "[!] [\  \] [&] [\ \]";N$(I);N$(I);N$(I);N$(I)
50 NEXT
60 PRINT USING "\    \";"abc","defghijk"
70 PRINT USING "!";"xyz";
80 PRINT USING "&";" tail"
90 PRINT USING "Name: & Age: ###";"Ann";34;"Bob";5
