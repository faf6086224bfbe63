ns::b(1).
::c.
+!g <- +other::t(1); ?ns::b(X); !inv::show; .print(default::item(y)).
