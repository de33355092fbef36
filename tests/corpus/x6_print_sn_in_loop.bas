10 FOR I=1 TO 3
20 PRINT "Item";I;"cost";I*1.5;"each" STEP
30 NEXT
