+!g <- a.
b(1).
!g.
r :- b(1).
{ apply_ap }
c.
