// The AP goal is posted with !!, inside if/elif/else, while, for, forks and plan terms.
!!look.

+!start
    <- if (mode(fast)) {
           !look
       } elif (mode(slow)) {
           !!look
       } else {
           for (.range(I, 1, 3)) { !look }
       };
       while (not done) { !look };
       !look |&| !other;
       .add_plan({ +!later <- !look }).

+!look : target(T)[ap(100)]
    <- point_at(T).
+!look
    <- .print("nothing to look at").

+!other <- .print("other").

+?target(T)[ap] <- camera_on; .wait(10); camera_off.
