+!g <- X > 1; X = f(Y); Y == Z; not W.
