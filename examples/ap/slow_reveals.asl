// A reveal that takes longer than a lifetime; a goal posted with !! from a plan.
!g.
+!g : a[ap(50)] & b[ap(100)] & c[ap] <- .print(all).
+!g : c[ap] & a[ap(50)] <- .print(ca).
+!g : a[ap(50)] <- .print(a_only); !!g2.
+!g2 : a[ap(50)] <- .print(g2a).
+!g2 <- .print(g2none).
+?a[ap] <- .print(ra); .wait(60); T = system.time; +a[lu(T)].
+?b[ap] <- .print(rb).
+?c[ap] <- .print(rc); +c.
