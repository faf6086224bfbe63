+!g(X) <- if (X > 2) { a } elif (X > 1) { b } elif (X > 0) { c; d } else { e }; f.
