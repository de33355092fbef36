10 REM INVOICE WITH PRINT USING AND A FIELD OVERFLOW
20 PRINT USING "\              \ ### @ ###.## = #####.##";"WIDGETS";12;3.5;42
30 PRINT USING "\              \ ### @ ###.## = #####.##";"GIZMO DELUXE MODEL";3;149.99;449.97
40 PRINT USING "\              \ ### @ ###.## = #####.##";"BOLTS";1500;.02;30
50 PRINT USING "TOTAL #####.##";521.97
60 PRINT USING "LARGE ###.##";123456.789
70 PRINT USING "SMALL #.#";-0.05
80 PRINT USING "PCT ##%";45
90 PRINT USING "_#_# ##";7
