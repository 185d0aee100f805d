"""Every malformed or unsupported input gives a PDDLError naming the source and the problem."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.errors import PDDLError
from scaleplan.pddl.model import Domain, Problem
from scaleplan.pddl.parse import parse_domain, parse_problem, read_domain, read_problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl

FIXTURES = Path(__file__).parent / "fixtures" / "pddl"
KITCHEN = (FIXTURES / "kitchen.pddl").read_text()
BLOCKS = (FIXTURES / "blocks.pddl").read_text()
PROBLEM = (FIXTURES / "blocks-p1.pddl").read_text()
SLICE_PRE = "(and (holding ?r ?k) (not (sliced ?t)))"


def _with_requirement(text: str, requirement: str) -> str:
    return text.replace(":equality)", f":equality {requirement})")


DOMAIN_CASES = {
    "unbalanced-open": (KITCHEN[:-3], "never closed"),
    "unbalanced-close": (KITCHEN + ")", "without a matching"),
    "unknown-predicate": (KITCHEN.replace("(and (sliced ?t))", "(and (slicd ?t))"), "slicd"),
    "unknown-type": (KITCHEN.replace("?k - knife ?t", "?k - knif ?t"), "knif"),
    "wrong-arity": (KITCHEN.replace("(clean ?p)", "(clean ?p ?t)"), "clean takes 1"),
    "missing-negative-preconditions": (KITCHEN.replace(":negative-preconditions", ""), ":negative-preconditions"),
    "missing-equality": (KITCHEN.replace(":equality", ""), ":equality"),
    "missing-typing": (KITCHEN.replace(":typing", ""), ":typing"),
    "empty": ("", "empty"),
    "only-whitespace": ("  \n\t ", "empty"),
    "only-comment": ("; nothing here\n", "only comments"),
    "binary": ("\x00\x01\x02(define", "binary"),
    "not-pddl": ("hello world", "not PDDL"),
    "conditional-effect": (
        _with_requirement(
            KITCHEN.replace("(and (sliced ?t))", "(and (when (holding ?r ?t) (sliced ?t)))"),
            ":conditional-effects",
        ),
        "conditional effect (when)",
    ),
    "disjunction": (
        _with_requirement(KITCHEN.replace(SLICE_PRE, "(or (holding ?r ?k) (sliced ?t))"), ":disjunctive-preconditions"),
        "disjunction (or)",
    ),
    "implication": (
        _with_requirement(
            KITCHEN.replace(SLICE_PRE, "(imply (holding ?r ?k) (sliced ?t))"), ":disjunctive-preconditions"
        ),
        "implication (imply)",
    ),
    "exists": (
        _with_requirement(
            KITCHEN.replace(SLICE_PRE, "(exists (?x - knife) (holding ?r ?x))"), ":existential-preconditions"
        ),
        "existential quantifier (exists)",
    ),
    "forall-precondition": (
        _with_requirement(
            KITCHEN.replace(SLICE_PRE, "(forall (?x - knife) (holding ?r ?x))"), ":universal-preconditions"
        ),
        "universal quantifier (forall)",
    ),
    "forall-effect": (
        _with_requirement(
            KITCHEN.replace("(and (sliced ?t))", "(and (forall (?x - plate) (clean ?x)))"),
            ":conditional-effects",
        ),
        "universal effect (forall)",
    ),
    "numeric-fluents": (
        _with_requirement(
            KITCHEN.replace("(:action PickUp", "(:functions (cost)) (:action PickUp"), ":numeric-fluents"
        ),
        "numeric fluents",
    ),
    "derived-predicate": (
        _with_requirement(
            KITCHEN.replace("(:action PickUp", "(:derived (clean ?l - location) (sliced ?l)) (:action PickUp"),
            ":derived-predicates",
        ),
        "derived",
    ),
    "unknown-constant": (KITCHEN.replace("(clean ?p) (not", "(clean plate9) (not"), "plate9"),
    "duplicate-action": (KITCHEN.replace("(:action Move", "(:action Slice"), "defined twice"),
    "empty-action": ("(define (domain x) (:action))", "unexpected"),
    "either-type": (KITCHEN.replace("?k - knife ?t", "?k - (either knife plate) ?t"), "either"),
    "undeclared-variable": (KITCHEN.replace("(clean ?p) (not", "(clean ?q) (not"), "?q"),
}


@pytest.mark.parametrize("name", sorted(DOMAIN_CASES))
def test_malformed_domain(name: str) -> None:
    text, expected = DOMAIN_CASES[name]
    with pytest.raises(PDDLError) as info:
        parse_domain(text, "bad.pddl")
    assert info.value.source == "bad.pddl"
    assert expected.lower() in str(info.value).lower(), str(info.value)


DOMAIN = parse_domain(BLOCKS)
PROBLEM_CASES = {
    "unbalanced": (PROBLEM[:-2], "never closed"),
    "empty": ("", "empty"),
    "other-domain": (PROBLEM.replace("(:domain blocks)", "(:domain logistics)"), "logistics"),
    "unknown-object-init": (PROBLEM.replace("(clear b)", "(clear d)"), "unknown object d"),
    "unknown-object-goal": (PROBLEM.replace("(on a b) (on", "(on a z) (on"), "unknown object z"),
    "unknown-predicate": (PROBLEM.replace("(clear b)", "(clean b)"), "unknown predicate clean"),
    "wrong-arity": (PROBLEM.replace("(clear b)", "(clear b c)"), "clear takes 1"),
    "unknown-type": (PROBLEM.replace("- block)", "- brick)"), "unknown type brick"),
    "duplicate-object": (PROBLEM.replace("A B C", "A B C A"), "twice"),
    "disjunctive-goal": (PROBLEM.replace("(and (on a b)", "(or (on a b)"), "disjunction (or)"),
    "variable-in-goal": (PROBLEM.replace("(on a b) (on", "(on ?x b) (on"), "variable ?x"),
    "metric": (PROBLEM[:-2] + " (:metric minimize (total-cost)))", ":metric"),
    "no-goal": (PROBLEM.replace("(:goal (and (on a b) (on b c)))", ""), ":goal"),
    "no-init": (
        PROBLEM.replace("(:init (clear a) (clear b) (ontable a) (on b c) (ontable c) (handempty))", ""),
        ":init",
    ),
    "domain-file": (BLOCKS, "domain file"),
    "binary": ("\x89PNG\r\n\x1a\n\x00\x00", "binary"),
    "numeric-init": (PROBLEM.replace("(handempty))", "(handempty) (= (cost) 1))"), "numeric"),
}


@pytest.mark.parametrize("name", sorted(PROBLEM_CASES))
def test_malformed_problem(name: str) -> None:
    text, expected = PROBLEM_CASES[name]
    with pytest.raises(PDDLError) as info:
        parse_problem(text, DOMAIN, "bad-problem.pddl")
    assert info.value.source == "bad-problem.pddl"
    assert expected.lower() in str(info.value).lower(), str(info.value)


def test_unreadable_files(tmp_path: Path) -> None:
    with pytest.raises(PDDLError, match="cannot read"):
        read_domain(tmp_path / "missing.pddl")
    junk = tmp_path / "junk.pddl"
    junk.write_bytes(b"\xff\xfe\x00\x81binary")
    with pytest.raises(PDDLError, match="binary"):
        read_domain(junk)
    with pytest.raises(PDDLError, match="binary"):
        read_problem(junk, DOMAIN)


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=200))
def test_random_text_never_crashes(text: str) -> None:
    for parse in (lambda t: parse_domain(t, "junk"), lambda t: parse_problem(t, DOMAIN, "junk")):
        try:
            result = parse(text)
        except PDDLError as exc:
            assert exc.source == "junk"
        else:  # accepted text must really be a definition, with the name it was given
            assert isinstance(result, (Domain, Problem))
            assert "define" in text.lower() and result.name in text.lower()


@settings(max_examples=150, deadline=None)
@given(st.data())
def test_mutated_domain_gives_pddl_error_or_a_domain(data: st.DataObject) -> None:
    text = KITCHEN
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 12)))
        text = (
            text[:i] + data.draw(st.sampled_from(["", "(", ")", "?x", " - ", "not", "and", "\x00", "foo"])) + text[j:]
        )
    try:
        domain = parse_domain(text, "mutant")
    except PDDLError as exc:
        assert exc.source == "mutant"
    else:
        assert parse_domain(domain_to_pddl(domain)) == domain


@settings(max_examples=100, deadline=None)
@given(st.data())
def test_mutated_problem_gives_pddl_error_or_a_problem(data: st.DataObject) -> None:
    text = PROBLEM
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 8)))
        text = text[:i] + data.draw(st.sampled_from(["", "(", ")", "?x", " - ", "not", "or", "d", "-"])) + text[j:]
    try:
        problem = parse_problem(text, DOMAIN, "mutant")
    except PDDLError as exc:
        assert exc.source == "mutant"
    else:
        assert parse_problem(problem_to_pddl(problem), DOMAIN) == problem


def test_deep_nesting_is_an_error_not_a_crash() -> None:
    deep = "(" * 5000 + ")" * 5000
    with pytest.raises(PDDLError):
        parse_domain(deep, "deep")
    with pytest.raises(PDDLError):
        parse_problem(f"(define (problem p) (:domain blocks) (:init) (:goal {deep}))", DOMAIN, "deep")
    with pytest.raises(PDDLError):
        parse_domain(f"(define (domain x) (:predicates {deep}))", "deep")


def test_a_problem_with_a_variable_in_its_init_is_refused_naming_the_atom() -> None:
    from scaleplan.pddl.model import Atom, TypedName

    ground = frozenset({Atom("on", ("a", "b")), Atom("clear", ("a",))})
    first = Problem("p", "d", (TypedName("a"), TypedName("b")), ground)
    assert Problem("p2", "d", first.objects, first.init).init is ground  # the same init, checked once
    with pytest.raises(ValueError, match=r"initial atom \(on \?x b\) is not ground"):
        Problem("p", "d", first.objects, ground | {Atom("on", ("?x", "b"))})
