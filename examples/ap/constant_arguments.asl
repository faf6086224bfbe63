// Plans with constant arguments reveal only when relevant; -!g handles failures.
!start.
+!start <- !g(1); !g(5); !g(home); .print(done).
+!g(home) : at(home)[ap] <- .print(already_home).
+!g(N) : big(N)[ap] & N > 3 <- .print(big(N)).
+!g(N) : small(N)[ap] <- .print(small(N)).
-!g(N)[error(E)] <- .print(failed(N, E)).
+?at(P)[ap] <- .print(look_at(P)).
+?big(N)[ap] <- .print(look_big(N)); +big(N).
+?small(N)[ap] <- .print(look_small(N)); if (N < 3) { +small(N) }.
