// Plans of one goal use different variable names and constant arguments.
!rescue(v1).

+!rescue(V) : victim(V, P)[ap(5000)] & battery(B) & B > 30
    <- fly_to(P);
       drop_buoy(V).
+!rescue(Who) : sighting(Who, Where)[ap(1000)]
    <- fly_to(Where);
       !rescue(Who).
+!rescue(base)
    <- land.
+!rescue(_)
    <- .print("giving up").

+?victim(V, P)[ap] <- camera_scan(V).
+?sighting(W, _)[ap] <- ask_operator(W).
