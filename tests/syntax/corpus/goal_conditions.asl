+!g : c <: done <- a.
+!k <: false <- b { +e <- f. +!s <- t. }.
