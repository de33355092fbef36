10 A$=STRING$(255,"X")
20 B$=A$+"Y"
