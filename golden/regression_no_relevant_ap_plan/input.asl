// Found by the equivalence property (tests/ap/test_regressions.py): the only AP
// plan of v is for v(1); revealing v(2) is a no-op (no test goal that would fail).
!g.

+!g : v(2)[ap] <- .print("p1").
+!g <- .print("p2").

+?v(1)[ap] <- .print("look at 1"); sense(v).
