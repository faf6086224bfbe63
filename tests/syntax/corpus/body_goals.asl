+!g <- !a; !!b; ?c(X); a(X); .print(X); lib.act(1); V.
