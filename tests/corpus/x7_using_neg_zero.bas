10 REM PRINT USING of tiny negatives that round to zero
20 FOR I=1 TO 6: READ X
30 PRINT USING "##.## ";X;: PRINT USING "+#.# ";X;: PRINT USING "#.#- ";X;: PRINT USING "$$#.## ";X
40 NEXT
50 DATA -0.001,-0.004,-0.005,-0.049,-0.05,0
