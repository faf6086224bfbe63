a.b.
x :- a.b.c.
+!g <- .print(a.b); lib.x.y(1).
