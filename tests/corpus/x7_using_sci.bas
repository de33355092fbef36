10 REM scientific notation with PRINT USING
20 FOR E=-6 TO 6 STEP 3
30 X=1.2345*10^E
40 PRINT USING "##.##^^^^  .####^^^^  #.#^^^^  +#.###^^^^";X;X;-X;X
50 NEXT
60 PRINT USING "##.##^^^^";0;-0
