// Belief-triggered plans with AP contexts (rewritten into an internal goal).
!start.
+!start <- +alarm(z1); .wait(10); +alarm(z2); .wait(10); -alarm(z1); .wait(10); .print(end).
+alarm(Z) : intruder(Z)[ap] <- .print(intruder(Z)).
-alarm(Z) : intruder(Z)[ap] <- .print(gone(Z)).
+?intruder(Z)[ap] <- .print(look(Z)); if (Z == z2) { +intruder(Z) }.
