@p1 +!g <- a.
@p2(1)[atomic, priority(2)] +!h <- b.
@[atomic] +!k <- c.
