// line comment
/* block
   comment */ b(1). // after
+!g <- /* inside */ a.
