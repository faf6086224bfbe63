// Found by the equivalence property (tests/ap/test_regressions.py): v(2) is
// revealed once, but under one-by-one (approach 4) its second conjunct is still
// tested before z is revealed.
!g.

+!g : not v(2)[ap(500)] & v(2)[ap(500)] & z[ap(100)] <- .print("p1").
-!g <- .print("g failed").

+?v(X)[ap] <- sense(v); .wait(40).
+?z[ap] <- .print("z seen"); +z.
