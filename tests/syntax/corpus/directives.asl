{ include("other.asl") }
{ apply_ap }
{ begin namespace(inv) }
item(1).
+!show <- ?item(X).
{ end }
{ begin ap(mode(2)) }
+!g <- a.
{ end }
