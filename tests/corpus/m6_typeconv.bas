10 A%=3.7: B%=-3.7: C%=3.5: D%=-3.5: E%=2.5
20 PRINT A%;B%;C%;D%;E%
30 F!=1/3: G#=F!: H#=1/3#: PRINT G#;H#;G#=H#
40 I%=32767: J=I%+1: PRINT J
50 K#=12345678.9#: L!=K#: M%=L!/1000: PRINT L!;M%
60 N$=STR$(A%)+STR$(F!): PRINT N$;LEN(N$)
