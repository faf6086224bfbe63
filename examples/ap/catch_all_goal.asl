// A +!G plan after the AP goal catches the goals without plans; it must not take
// the generated update goals or the bare events.
!start.
+!start <- !g; !h(1).
+!g : b[ap] <- .print(y).
+!g <- .print(z).
+!G <- .print(catch).
+?b[ap] <- .print(look).
