// Lifetimes expire between deliberations (.wait); one-by-one stops at not d.
!start.
+!start <- !g; .wait(300); !g; !g.
+!g : b[ap(1000)] & c[ap(200)] & not d[ap] <- .print(first).
+!g : c[ap(200)] <- .print(second).
+!g <- .print(none).
+?b[ap] <- .print(rb); T = system.time; -+b[lu(T)].
+?c[ap] <- .print(rc); T = system.time; +c[lu(T)].
+?d[ap] <- .print(rd).
