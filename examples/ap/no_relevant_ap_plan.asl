// The only AP plan for v has a constant argument: revealing v(2) is a no-op
// (no AP plan is relevant), so v(2) acts as a regular belief and g0 fails.
!start.
+!start <- !g0; !g1.
+!g0 : v(2)[ap] <- .print("g0.1").
-!g0 <- .print("g0 failed").
+!g1 : v(1)[ap] <- .print("g1.1").
+?v(1)[ap] <- .print("look at 1"); +v(1).
