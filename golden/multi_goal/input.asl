// Several goals share plans with and without AP literals, and failure plans.
!patrol.

+!patrol : obstacle(ahead)[ap(500)]
    <- turn;
       !patrol.
+!patrol : battery(B) & B < 20
    <- !recharge.
+!patrol
    <- forward;
       !patrol.
-!patrol[error(E)]
    <- .print("patrol failed: ", E);
       !recharge.

+!recharge : station(S)[ap(2000)] & not busy(S)[ap(1000)]
    <- go_to(S);
       charge.
+!recharge
    <- .print("no station in sight").
-!recharge
    <- .print("cannot recharge").

+!report <- .print("report: no AP here").

+?obstacle(D)[ap] <- sonar(D).
+?station(S)[ap] <- scan_stations.
+?busy(S)[ap] <- ask_station(S).
