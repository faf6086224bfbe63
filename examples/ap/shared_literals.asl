// Two plans share AP literals; one context is false after its reveals.
!start.
+!start <- !g(1); !g(2).
+!g(X) : a(X)[ap(100)] & b[ap] & nope <- .print(p1(X)).
+!g(X) : b[ap] & a(X)[ap(100)] & X > 1 <- .print(p2(X)).
+!g(_) <- .print(p3).
+?a(X)[ap] <- .print(reveal_a(X)); T = system.time; +a(X)[lu(T)].
+?b[ap] <- .print(reveal_b); +b.
