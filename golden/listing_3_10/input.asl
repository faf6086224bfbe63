!g.

+!g: b[ap(1000)] & d[ap(3000)]
    <- .print("GOAL G1").

+!g
    <- .print("GOAL G2!").

+?b[ap]
    <- .time(HH,MM,SS);
       +b[ap(_),lu(HH,MM,SS)];
       .print("Active perception plan for b").

+?d[ap]
    <- .print("Active perception plan for d").
