10 REM string fields wider than the strings, and a long format
20 A$="Hi": B$="A longer string than the field"
30 PRINT USING "\                  \|";A$;B$
40 PRINT USING "!!!";"abc";"de";"f"
50 PRINT USING "&=&";"key";"value"
60 PRINT USING "\ \\ \";"abc";"xyz"
