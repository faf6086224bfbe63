// A plan triggered by a belief addition, with an AP literal in its context.
+alarm(Zone)[source(percept)] : intruder(Zone)[ap(500)]
    <- .print("intruder in ", Zone).
+alarm(Zone)
    <- .print("false alarm in ", Zone).

+?intruder(Z)[ap] <- camera(Z).
