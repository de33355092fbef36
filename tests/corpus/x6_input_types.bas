10 INPUT "int";I%
20 INPUT "dbl";D#
30 INPUT "sng";S!
40 PRINT I%;D#;S!
50 INPUT "hex";H
60 PRINT H
