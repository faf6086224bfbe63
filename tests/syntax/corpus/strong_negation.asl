~p.
+!g : ~p & not ~q <- -~p; +~q.
