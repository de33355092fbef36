10 REM literal text and fields together
20 PRINT USING "Item #### costs $$##.## (qty ###)";12;3.5;7
30 PRINT USING "A_##B";5
40 PRINT USING "Value: ##.## ##.## ##.##";1;2
50 PRINT USING "[###]";1;22;333;4444
60 PRINT USING "Name: \   \ Score: ###%";"Anderson";88.6;"Li";100
