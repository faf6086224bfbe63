+!g <- .add_plan({ @l +!h(X) : X > 1 <- .print(X) }); .wait({+b}); .relevant_plans({ +!h(_) }, _, L); R = { p :- q & r }; B = { a; !b }; E = { }; P = { @L +!T : C <- B }.
