// Labelled plans keep their labels; the ap annotation of a label is how
// `annotation = plans` marks a whole context.
!g.

@fast[ap(200)]
+!g : near(X) & clear(X)
    <- go(X).
@slow
+!g : far(X)[ap(1000)]
    <- .print("far: ", X).
@fallback[atomic]
+!g
    <- .print("stay").

+?near(X)[ap] <- sense_near.
+?clear(X)[ap] <- sense_clear.
+?far(X)[ap] <- sense_far.
