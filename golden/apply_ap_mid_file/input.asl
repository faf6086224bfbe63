// The Java library's directive: only what is above `{ apply_ap }` is rewritten.
!g.
!h.

+!g : b[ap(1000)] <- .print("g with b").
+!g <- .print("g without b").

+?b[ap] <- .print("perceiving b").

{ apply_ap }

// below the directive: not rewritten (h keeps its AP-looking context as is)
+!h : c[ap] <- .print("h").
+!h <- .print("h without c").
