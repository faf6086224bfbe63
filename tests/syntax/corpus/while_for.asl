+!g <- while (c(X) & X < 10) { -+c(X + 1) } for (.member(Y, [1, 2])) { .print(Y) }; done.
