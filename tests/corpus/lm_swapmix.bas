10 REM SWAP ARRAY ELEMENTS AND STRINGS
20 DIM A$(3): A$(1)="ONE": A$(2)="TWO": A$(3)="THREE"
30 SWAP A$(1),A$(3): PRINT A$(1);" ";A$(2);" ";A$(3)
40 X#=1.5#: Y#=2.5#: SWAP X#,Y#: PRINT X#;Y#
50 I%=5: DIM B%(2): B%(1)=9: SWAP I%,B%(1): PRINT I%;B%(1)
