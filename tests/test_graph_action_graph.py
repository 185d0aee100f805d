"""The action graph on the paper's example and on generated domains."""

from __future__ import annotations

import json
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.graph.action_graph import action_graph
from scaleplan.pddl.model import ActionSchema, Atom, Domain, Literal, Predicate, TypedName
from scaleplan.pddl.parse import read_domain

FIXTURES = Path(__file__).parent / "fixtures" / "pddl"


def test_paper_example_strict_chain() -> None:
    graph = action_graph(read_domain(FIXTURES / "kitchen.pddl"))
    assert ("pickup", "slice") in graph.strict_edges  # holding(robot, item) gives holding(robot, knife)
    assert ("slice", "place") in graph.strict_edges  # sliced(tomato)
    assert ("move", "pickup") in graph.relaxed_edges  # at(...) is only part of PickUp's PRE
    assert ("place", "slice") not in graph.edges
    assert graph.static_predicates == ("clean",)
    assert graph.backward_closure(("place",)) == ("move", "pickup", "place", "slice")
    assert graph.predecessors("slice") == ("pickup",)


def test_graph_is_cached_and_deterministic() -> None:
    domain = read_domain(FIXTURES / "kitchen.pddl")
    again = read_domain(FIXTURES / "kitchen.pddl")
    assert action_graph(domain) is action_graph(again)
    graph = action_graph(domain)
    data = json.loads(graph.to_json())
    assert [n["name"] for n in data["nodes"]] == ["move", "pickup", "place", "slice"]
    assert ["pickup", "slice"] in data["strict_edges"]
    assert '"pickup" -> "slice";' in graph.to_dot()
    assert '"move" -> "pickup" [style=dashed];' in graph.to_dot()
    assert "pickup -> slice" in graph.to_text()


def test_a_delete_effect_satisfies_a_negative_precondition() -> None:
    p = Predicate("p", (TypedName("?x"),))
    closer = ActionSchema("closer", (TypedName("?x"),), del_effects=(Atom("p", ("?x",)),))
    needs_not = ActionSchema(
        "needs-not", (TypedName("?x"),), (Literal(Atom("p", ("?x",)), positive=False),), (Atom("q", ("?x",)),)
    )
    needs_p = ActionSchema("needs-p", (TypedName("?x"),), (Literal(Atom("p", ("?x",))),), (Atom("q", ("?x",)),))
    d = Domain("d", predicates=(p, Predicate("q", (TypedName("?x"),))), actions=(closer, needs_not, needs_p))
    graph = action_graph(d)
    assert graph.strict_edges == (("closer", "needs-not"),)  # PRE(needs-not) = {¬p(object)} ⊆ EFF(closer)
    assert graph.relaxed_edges == ()  # nothing adds p: (p ?x) can only hold initially, so it is not in PRE
    assert [str(s) for s in graph.pre[graph.nodes.index("needs-not")]] == ["¬p(object)"]
    assert graph.pre[graph.nodes.index("needs-p")] == ()


def test_household_put_needs_open() -> None:
    """The modelling gap of the positive-only graph: PutObject's ¬shut(item) now has an edge from OpenObject."""
    from scaleplan.domains import load_domain

    graph = action_graph(load_domain("household"))
    assert "openobject" in graph.predecessors("putobject")
    assert "openobject" in graph.backward_closure(("putobject",))
    # restoring a free hand: PutObject after SliceObject (the paper's failure case (b)) is reachable too
    assert {"putobject", "drophandobject", "pickupobject"} <= set(graph.backward_closure(("sliceobject",)))


def test_unrelated_types_do_not_match() -> None:
    types = (("a", "object"), ("b", "object"))
    p = Predicate("p", (TypedName("?x"),))
    make_a = ActionSchema("make-a", (TypedName("?x", "a"),), add_effects=(Atom("p", ("?x",)),))
    use_b = ActionSchema("use-b", (TypedName("?x", "b"),), (Literal(Atom("p", ("?x",))),), (Atom("p", ("?x",)),))
    d = Domain("d", types=types, predicates=(p,), actions=(make_a, use_b))
    assert action_graph(d).edges == ()


@st.composite
def domains(draw: st.DrawFn) -> Domain:
    preds = [Predicate(f"p{i}", (TypedName("?x"),)) for i in range(4)]
    actions = []
    for i in range(draw(st.integers(1, 5))):
        pre = draw(st.sets(st.integers(0, 3), max_size=3))
        add = draw(st.sets(st.integers(0, 3), max_size=3))
        actions.append(
            ActionSchema(
                f"a{i}",
                (TypedName("?v"),),
                tuple(Literal(Atom(f"p{j}", ("?v",))) for j in sorted(pre)),
                tuple(Atom(f"p{j}", ("?v",)) for j in sorted(add)),
            )
        )
    return Domain("gen", predicates=tuple(preds), actions=tuple(actions))


@settings(max_examples=100, deadline=None)
@given(domains())
def test_edges_follow_the_definition(domain: Domain) -> None:
    graph = action_graph(domain)
    adds = {a.name: {x.predicate for x in a.add_effects} for a in domain.actions}
    fluent = {x.predicate for a in domain.actions for x in a.add_effects}
    pres = {a.name: {lit.atom.predicate for lit in a.preconditions} & fluent for a in domain.actions}
    strict = {(a, b) for a in adds for b in pres if a != b and pres[b] and pres[b] <= adds[a]}
    assert set(graph.strict_edges) == strict
    has_in = {b for _, b in strict}
    has_out = {a for a, _ in strict}
    relaxed = {
        (a, b)
        for a in adds
        for b in pres
        if a != b and (a, b) not in strict and pres[b] & adds[a] and (b not in has_in or a not in has_out)
    }
    assert set(graph.relaxed_edges) == relaxed
