grand(X, Z) :- parent(X, Y) & parent(Y, Z).
ok :- not bad | forced.
