// Options written in the program: a block with its own approach.
!g.

{ begin ap(mode(individual), context('one-by-one'), expiry(time), order(lifetime)) }
+!g : b[ap(1000)] & c[ap(3000)] <- .print("both").
+!g : c[ap(3000)] <- .print("only c").
{ end }

+?b[ap] <- .print("perceiving b").
+?c[ap] <- .print("perceiving c").
