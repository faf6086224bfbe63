+!g(X[ap(T)]) : X[a] <- .print(T).
+!h[source(A)|R] <- ?b(1)[x | Rest].
