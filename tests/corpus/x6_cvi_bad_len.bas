10 PRINT CVI("ab");CVS("abcd");CVD("abcdefgh")
20 PRINT CVI("a")
