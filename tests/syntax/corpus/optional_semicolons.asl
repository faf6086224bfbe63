+!g <- if (a) { b } c; while (d) { e; } for (f) { g };.
