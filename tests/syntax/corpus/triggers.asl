+b <- a.
-b <- a.
+!g <- a.
-!g <- a.
+?q <- a.
-?q <- a.
^!g[state(S)] <- .print(S).
+~neg <- a.
+!G <- a.
-!_ <- a.
+!ns::g <- a.
+b.
