+!g <- .
+!h : true.
