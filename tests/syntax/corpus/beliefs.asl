b(1)[a].
c.
~d(2, "s").
e([1, 2], x)[source(self), k(3)].
