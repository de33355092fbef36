10 PRINT USING "[#.#][##.##][###][+#][#-]";1.25;-3.333;7;8;9
20 PRINT USING "[**##][$$##][**$##]";3;4;5
30 PRINT USING "[#,###][##.##^^^^][!][\ \][&]";1234;5;"xyz";"pqrs";"tu"
40 PRINT USING "[_#][_\][_&]";
50 PRINT
60 PRINT USING "a#b##c";1;22
