10 A=12.5: B%=-7: C#=1/9: D$="X"
20 PRINT A;B%;C#;D$;A*B%
30 PRINT A B% D$
40 PRINT -A;-B%;-C#
50 PRINT A/0.5;B%/2;C#*9
