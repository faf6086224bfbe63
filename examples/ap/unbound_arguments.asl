// A goal posted with a free variable; AP literals under not, | and .count.
!start.
+!start <- !g(X); .print(got(X)); !h; .print(after_h).
+!g(1) : q(1)[ap] <- .print(one).
+!g(Y) : q(Y)[ap] <- .print(any(Y)).
+!h : not r[ap] | s[ap] <- .print(h1).
+!h : .count(r[ap], 1) <- .print(h2).
+?q(N)[ap] <- .print(look_q(N)); +q(2).
+?r[ap] <- .print(look_r); +r.
+?s[ap] <- .print(look_s).
