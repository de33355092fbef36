10 REM CHAIN MERGE an overlay of subroutines, keeping variables and files
20 OPEN "O",#1,"CM.DAT"
30 X=7:Y$="kept"
40 PRINT "main: X=";X;Y$
50 CHAIN MERGE "OVL",1000
60 PRINT "not here"
