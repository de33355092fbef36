10 REM WRITE of odd values to the console
20 WRITE 1,-1,0,.5,1E20,1.23456789#
30 WRITE "a"+CHR$(34),"",CHR$(44)
50 A%=-32768: WRITE A%,A%/2
60 WRITE 1/3,1/3#
