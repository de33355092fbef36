10 DEF FNH$(X#)=HEX$(CVI(MID$(MKD$(X#),1,2)))+" "+HEX$(CVI(MID$(MKD$(X#),3,2)))+" "+HEX$(CVI(MID$(MKD$(X#),5,2)))+" "+HEX$(CVI(MID$(MKD$(X#),7,2)))
20 FOR I=1 TO 15
30 X#=I*1.1#
40 PRINT I;FNH$(SQR(X#));" ";FNH$(X#*X#);" ";FNH$(X#/3)
50 NEXT
