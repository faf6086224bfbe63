// Found by the equivalence property (tests/ap/test_regressions.py): for !g(1),
// v(X) of the first plan and v(1) of the second are the same AP literal, known
// only once relevance binds X. Under relevant-plans (approach 1) and
// end-of-context (approach 4) it is revealed once, decided at run time.
!g(1).

+!g(X) : v(X)[ap] & (v(1)[ap] | alarm) & r(5) <- .print("first").
+!g(Y) : v(1)[ap] <- .print("second").

+?v(X)[ap] <- sense(v).
