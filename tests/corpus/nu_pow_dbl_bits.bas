10 DEF FNH$(X#)=HEX$(CVI(MID$(MKD$(X#),1,2)))+" "+HEX$(CVI(MID$(MKD$(X#),3,2)))+" "+HEX$(CVI(MID$(MKD$(X#),5,2)))+" "+HEX$(CVI(MID$(MKD$(X#),7,2)))
20 FOR I=-2 TO 5
30 A#=1.25#
40 PRINT I;FNH$(A#^I);" ";FNH$(3#^I)
50 NEXT
