// The worker receives `.send(worker, achieve, inspect(Area))` from a boss agent:
// the goal arrives as !inspect(Area)[source(boss)], without the ap annotation,
// and enters the rewritten plans through the bare entry plan. The user plan
// reads the sender from source(Who), which is forwarded through the chain.
+!inspect(Area)[source(Who)] : damage(Area, Level)[ap(3000)]
    <- .send(Who, tell, damage(Area, Level)).
+!inspect(Area)[source(Who)]
    <- .send(Who, tell, no_damage(Area)).

+?damage(A, _)[ap] <- fly_over(A); take_picture(A).
