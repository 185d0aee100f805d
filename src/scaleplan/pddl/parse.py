"""Read PDDL domains and problems into scaleplan's model (:mod:`scaleplan.pddl.model`).

Domains go through the ``pddl`` package (AI-Planning); problems through our own
linear-time S-expression reader (:mod:`scaleplan.pddl.sexpr`), because problems
get big (10,000 objects, 50,000 initial atoms) and are checked against the domain
here anyway. Every bad input becomes a :class:`~scaleplan.errors.PDDLError` with
the source and what is wrong; unsupported constructs (conditional effects,
quantifiers, disjunction, implication, numeric fluents, derived predicates) are
rejected naming the construct and the action.

The result is canonical so that parse -> print -> parse is the identity:
names lower-cased, predicates/actions/constants/objects sorted by name,
preconditions, effects and goals sorted and de-duplicated (parameter order is kept).

>>> d = parse_domain('''(define (domain d) (:requirements :strips)
...   (:predicates (p ?x) (q ?x)) (:action A :parameters (?x) :precondition (P ?x) :effect (q ?x)))''')
>>> d.actions[0].name, [str(l) for l in d.actions[0].preconditions]
('a', ['(p ?x)'])
"""

from __future__ import annotations

import functools
import re
from itertools import pairwise
from pathlib import Path
from typing import Any

from scaleplan.errors import PDDLError
from scaleplan.files import MB, read_bytes
from scaleplan.pddl.model import (
    EQUALITY,
    ROOT_TYPE,
    ActionSchema,
    Atom,
    Domain,
    Literal,
    Predicate,
    Problem,
    TypedName,
)
from scaleplan.pddl.sexpr import SExpr, read_sexpr

_BINARY = re.compile(r"[\x00-\x08\x0b\x0e-\x1f\x7f\ufffd]")

_UNSUPPORTED_FORMULA = {
    "Or": "disjunction (or)",
    "Imply": "implication (imply)",
    "OneOf": "non-deterministic choice (oneof)",
    "ForallCondition": "universal quantifier (forall)",
    "ExistsCondition": "existential quantifier (exists)",
    "When": "conditional effect (when)",
    "Forall": "universal effect (forall)",
    "DerivedPredicate": "derived predicate",
}


def _check_text(text: object, source: str) -> str:
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError:
            raise PDDLError(source, "binary data, not PDDL text: expected a UTF-8 text file") from None
    if not isinstance(text, str):
        raise PDDLError(source, f"expected PDDL text, got {type(text).__name__}")
    if not text.strip():
        raise PDDLError(source, "the file is empty: expected (define ...)")
    bad = _BINARY.search(text)
    if bad is not None:
        line = text.count("\n", 0, bad.start()) + 1
        raise PDDLError(source, f"line {line}: binary data (control character {bad.group()!r}), not PDDL text")
    return text


@functools.cache
def _domain_lark() -> Any:
    from lark import Lark
    from pddl.parser import GRAMMAR_FILE, PARSERS_DIRECTORY

    # cache=True: lark keeps the analysed grammar in the temp directory, keyed by the grammar's hash; building
    # it is a quarter of a second, most of what `scaleplan plan` spends before the pipeline starts.
    return Lark(GRAMMAR_FILE.read_text(), parser="lalr", import_paths=[PARSERS_DIRECTORY], start="domain",
                cache=True)


def _lark_message(exc: Exception) -> str:
    from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken, VisitError

    if isinstance(exc, VisitError):
        exc = exc.orig_exc
    if isinstance(exc, UnexpectedEOF):
        return "unexpected end of file (missing ')'?)"
    if isinstance(exc, UnexpectedToken):
        token = str(exc.token) or "end of file"
        return f"line {exc.line}, column {exc.column}: unexpected {token!r}"
    if isinstance(exc, UnexpectedCharacters):
        return f"line {exc.line}, column {exc.column}: unexpected character {exc.char!r}"
    if isinstance(exc, UnexpectedInput):
        return f"line {exc.line}, column {exc.column}: cannot parse here"
    text = str(exc).strip() or type(exc).__name__
    return text.splitlines()[0] if len(text) < 300 else text[:300] + "..."


def _check_parameters(tree: SExpr, source: str) -> None:
    """Refuse an action whose parameter list names a variable twice, ``(?x ?x)``: read as one, it is wrong."""
    for form in tree[2:] if isinstance(tree, list) else ():
        if not (isinstance(form, list) and form and form[0] == ":action" and len(form) > 1):
            continue
        for key, value in pairwise(form):
            if key == ":parameters" and isinstance(value, list):
                names = [v for v in value if isinstance(v, str) and v.startswith("?")]
                repeated = sorted({n for n in names if names.count(n) > 1})
                if repeated:
                    raise PDDLError(source, f"action {form[1]}: parameter {', '.join(repeated)} is listed twice")


def parse_domain(text: str, source: str = "<string>") -> Domain:
    """The domain in ``text``; PDDLError(source, what) on any malformed or unsupported input."""
    text = _check_text(text, source)
    _check_parameters(read_sexpr(text, source), source)  # clear messages before Lark's, which are not
    from pddl.parser.domain import DomainTransformer

    try:
        tree = _domain_lark().parse(_root_type_stand_in(text.lower(), source))
        parsed = DomainTransformer().transform(tree)
    except RecursionError:
        raise PDDLError(source, "nested too deeply to read") from None
    except Exception as exc:  # the pddl package raises lark errors, ValueError, AssertionError, ...
        raise PDDLError(source, _lark_message(exc)) from None
    return _domain_from_pddl(parsed, source)


_TYPES_SECTION = re.compile(r"\(\s*:types\b")
_ROOT_MENTION = re.compile(r"(?<![\w\-?])object(?![\w\-])")
_ROOT_STAND_IN = "scaleplan-root-type"  # what the grammar is given for PDDL's root type "object"


def _root_type_stand_in(text: str, source: str) -> str:
    """``text`` with PDDL's root type ``object`` written as a declared stand-in the ``pddl`` grammar accepts.

    ``pddl`` treats ``object`` as a keyword in ``(:types ...)`` (the paper's Fig. 2 declares
    ``(:types robot object location)``) and rejects ``?o - object`` unless the type is declared. The
    stand-in is mapped back to ``object`` when the parsed domain is converted. Giving ``object`` a parent
    is an error.
    """
    found = _TYPES_SECTION.search(text)
    if found is None or not _ROOT_MENTION.search(text):
        return text
    end = text.find(")", found.end())
    if end < 0:
        return text  # unbalanced: the S-expression reader has already said so
    section = re.sub(r";[^\n]*", "", text[found.end():end]).split()
    for i, word in enumerate(section):
        if word == ROOT_TYPE and i + 1 < len(section) and section[i + 1] == "-":
            parent = section[i + 2] if i + 2 < len(section) else "?"
            raise PDDLError(source, f"(:types ...) gives the root type object a parent ({parent}); it has none")
    declare = "" if ROOT_TYPE in section else f" {_ROOT_STAND_IN}"  # declared last: it has no parent
    return f"{_ROOT_MENTION.sub(_ROOT_STAND_IN, text[:end])}{declare}{_ROOT_MENTION.sub(_ROOT_STAND_IN, text[end:])}"


def _type_of(term: Any, where: str, source: str) -> str:
    tags = sorted(str(t) for t in term.type_tags)
    if len(tags) > 1:
        raise PDDLError(source, f"{where}: (either {' '.join(tags)}) types are not supported; use one type")
    return ROOT_TYPE if not tags or tags[0] == _ROOT_STAND_IN else tags[0]


def _term(term: Any) -> str:
    from pddl.logic.terms import Variable

    return f"?{term.name}" if isinstance(term, Variable) else str(term.name)


def _atom(formula: Any, where: str, source: str) -> Atom:
    from pddl.logic.predicates import EqualTo
    from pddl.logic.predicates import Predicate as PddlPredicate

    if isinstance(formula, EqualTo):
        return Atom(EQUALITY, (_term(formula.left), _term(formula.right)))
    if isinstance(formula, PddlPredicate):
        return Atom(str(formula.name), tuple(_term(t) for t in formula.terms))
    raise PDDLError(source, f"{where}: {_construct(formula)} is not supported (only literals and (and ...))")


def _construct(formula: Any) -> str:
    kind = type(formula).__name__
    if kind in _UNSUPPORTED_FORMULA:
        return _UNSUPPORTED_FORMULA[kind]
    module = type(formula).__module__
    if "functions" in module:
        return f"numeric expression ({formula})"
    return f"{kind} ({formula})"


def _conjuncts(formula: Any, where: str, source: str) -> list[Any]:
    from pddl.logic.base import And

    if formula is None:
        return []
    if isinstance(formula, And):
        out: list[Any] = []
        for op in formula.operands:
            out.extend(_conjuncts(op, where, source))
        return out
    return [formula]


def _literals(formula: Any, where: str, source: str) -> tuple[Literal, ...]:
    from pddl.logic.base import Not

    lits = set()
    for part in _conjuncts(formula, where, source):
        if isinstance(part, Not):
            lits.add(Literal(_atom(part.argument, where, source), positive=False))
        else:
            lits.add(Literal(_atom(part, where, source)))
    return tuple(sorted(lits))


def _action(action: Any, source: str) -> ActionSchema:
    name = str(action.name)
    where = f"action {name}"
    params = tuple(TypedName(f"?{v.name}", _type_of(v, f"{where}, parameter ?{v.name}", source)) for v in action.terms)
    preconditions = _literals(action.precondition, f"{where}, precondition", source)
    effects = _literals(action.effect, f"{where}, effect", source)
    for lit in effects:
        if lit.atom.predicate == EQUALITY:
            raise PDDLError(source, f"{where}, effect: equality {lit} cannot be an effect")
    add = tuple(sorted({lit.atom for lit in effects if lit.positive}))
    delete = tuple(sorted({lit.atom for lit in effects if not lit.positive}))
    try:
        return ActionSchema(name, params, preconditions, add, delete)
    except ValueError as exc:
        raise PDDLError(source, str(exc)) from None


def _domain_from_pddl(parsed: Any, source: str) -> Domain:
    if parsed.derived_predicates:
        first = sorted(str(p.predicate.name) for p in parsed.derived_predicates)[0]
        raise PDDLError(source, f"derived predicates (:derived {first} ...) are not supported")
    if parsed.functions:
        raise PDDLError(source, "numeric fluents (:functions) are not supported")
    types = tuple(
        sorted(
            (str(t), str(parent) if parent and str(parent) != _ROOT_STAND_IN else ROOT_TYPE)
            for t, parent in parsed.types.items()
            if str(t) not in (ROOT_TYPE, _ROOT_STAND_IN)
        )
    )
    constants = tuple(
        sorted(TypedName(str(c.name), _type_of(c, f"constant {c.name}", source)) for c in parsed.constants)
    )
    predicates = tuple(
        sorted(
            (
                Predicate(
                    str(p.name),
                    tuple(
                        TypedName(_term(t), _type_of(t, f"predicate {p.name}, parameter {_term(t)}", source))
                        for t in p.terms
                    ),
                )
                for p in parsed.predicates
            ),
            key=lambda p: p.name,
        )
    )
    actions = tuple(sorted((_action(a, source) for a in parsed.actions), key=lambda a: a.name))
    requirements = tuple(sorted(str(r) for r in parsed.requirements))
    try:
        domain = Domain(str(parsed.name), requirements, types, constants, predicates, actions)
        for t, _ in types:
            domain.supertypes(t)
    except ValueError as exc:
        raise PDDLError(source, str(exc)) from None
    _check_constants_used(domain, source)
    _check_requirements(domain, source)
    return domain


def _check_requirements(domain: Domain, source: str) -> None:
    """The pddl package checks most requirements; it lets negative preconditions and equality through."""
    declared = set(domain.requirements)
    if ":adl" in declared:
        return
    for a in domain.actions:
        for lit in a.preconditions:
            if lit.atom.predicate == EQUALITY and ":equality" not in declared:
                raise PDDLError(source, f"action {a.name} uses {lit} but :equality is not in :requirements")
            if not lit.positive and lit.atom.predicate != EQUALITY and ":negative-preconditions" not in declared:
                raise PDDLError(
                    source, f"action {a.name} uses {lit} but :negative-preconditions is not in :requirements"
                )


def _check_constants_used(domain: Domain, source: str) -> None:
    constants = {c.name for c in domain.constants}
    for a in domain.actions:
        for atom in (*(lit.atom for lit in a.preconditions), *a.add_effects, *a.del_effects):
            for arg in atom.args:
                if not arg.startswith("?") and arg not in constants:
                    raise PDDLError(source, f"action {a.name}: {arg} in {atom} is neither a parameter nor a constant")


def read_domain(path: Path | str) -> Domain:
    """Read and parse a domain file; PDDLError if it cannot be read or parsed."""
    return parse_domain(_read(Path(path), MAX_DOMAIN_BYTES), str(path))


def read_problem(path: Path | str, domain: Domain) -> Problem:
    """Read and parse a problem file for ``domain``; PDDLError if it cannot be read or parsed."""
    return parse_problem(_read(Path(path), MAX_PROBLEM_BYTES), domain, str(path))


MAX_DOMAIN_BYTES = 1 * MB
"""Largest domain file read (the household domain is 20 KB)."""
MAX_PROBLEM_BYTES = 16 * MB
"""Largest problem file read (a 10 000-object problem is about 1 MB)."""


def _read(path: Path, limit: int) -> str:
    try:
        data = read_bytes(path, limit=limit)
    except OSError as exc:
        raise PDDLError(str(path), f"cannot read the file ({exc.strerror or exc}): check the path") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise PDDLError(str(path), "binary data, not PDDL text: expected a UTF-8 text file") from None


# --- problems ---------------------------------------------------------------------------------------------------


def parse_problem(text: str, domain: Domain, source: str = "<string>") -> Problem:
    """The problem in ``text``, checked against ``domain`` (domain name, objects, predicates, arities, types)."""
    text = _check_text(text, source)
    tree = read_sexpr(text, source)
    try:
        return _ProblemReader(domain, source).read(tree)
    except RecursionError:
        raise PDDLError(source, "nested too deeply to read: expected atoms like (pred obj ...)") from None


class _ProblemReader:
    def __init__(self, domain: Domain, source: str) -> None:
        self.domain = domain
        self.source = source
        self.signatures = {p.name: tuple(param.type for param in p.parameters) for p in domain.predicates}
        self.known_types = {ROOT_TYPE, *(t for t, _ in domain.types), *(p for _, p in domain.types)}
        self.object_types: dict[str, str] = {c.name: c.type for c in domain.constants}
        self._supertypes: dict[str, frozenset[str]] = {}

    def fail(self, what: str) -> PDDLError:
        return PDDLError(self.source, what)

    def read(self, tree: SExpr) -> Problem:
        if not isinstance(tree, list) or len(tree) < 2 or tree[0] != "define":
            raise self.fail("expected (define (problem NAME) (:domain NAME) ...)")
        head = tree[1]
        if not (isinstance(head, list) and len(head) == 2 and head[0] == "problem" and isinstance(head[1], str)):
            if isinstance(head, list) and head and head[0] == "domain":
                raise self.fail("this is a domain file, not a problem: expected (define (problem NAME) ...)")
            raise self.fail("expected (problem NAME) after define")
        name = head[1]
        sections: dict[str, list[SExpr]] = {}
        for section in tree[2:]:
            if not isinstance(section, list) or not section or not isinstance(section[0], str):
                raise self.fail(f"problem {name}: expected a section like (:init ...), got {_show(section)}")
            key = section[0]
            if key in sections:
                raise self.fail(f"problem {name}: section {key} appears twice")
            sections[key] = section[1:]
        unknown = sorted(set(sections) - {":domain", ":requirements", ":objects", ":init", ":goal"})
        if unknown:
            construct = "metrics (:metric)" if ":metric" in unknown else f"section {unknown[0]}"
            raise self.fail(f"problem {name}: {construct} is not supported")
        dom = sections.get(":domain")
        if dom is None or len(dom) != 1 or not isinstance(dom[0], str):
            raise self.fail(f"problem {name}: missing or malformed (:domain NAME)")
        if dom[0] != self.domain.name:
            raise self.fail(f"problem {name} is for domain {dom[0]!r}, but the domain given is {self.domain.name!r}")
        objects = self.typed_list(sections.get(":objects", []), f"problem {name}, :objects")
        for obj in objects:
            if obj.type not in self.known_types:
                raise self.fail(f"problem {name}: object {obj.name} has unknown type {obj.type}")
            if obj.name in self.object_types:
                raise self.fail(f"problem {name}: object {obj.name} is declared twice (or is a domain constant)")
            self.object_types[obj.name] = obj.type
        if ":init" not in sections:
            raise self.fail(f"problem {name}: missing (:init ...)")
        init = set()
        for fact in sections[":init"]:
            if isinstance(fact, list) and fact and fact[0] == "not":
                continue  # closed world: negative initial facts say nothing
            atom = self.atom(fact, f"problem {name}, :init")
            if atom.predicate == EQUALITY:
                raise self.fail(f"problem {name}, :init: {atom} - numeric fluents / equality facts are not supported")
            init.add(atom)
        goal_section = sections.get(":goal")
        if goal_section is None or len(goal_section) != 1:
            raise self.fail(f"problem {name}: expected exactly one formula in (:goal ...)")
        goal = self.goal(goal_section[0], f"problem {name}, :goal")
        try:
            return Problem(name, self.domain.name, tuple(sorted(objects)), frozenset(init), goal)
        except ValueError as exc:
            raise self.fail(str(exc)) from None

    def typed_list(self, items: list[SExpr], where: str) -> list[TypedName]:
        out: list[TypedName] = []
        pending: list[str] = []
        i = 0
        while i < len(items):
            item = items[i]
            if not isinstance(item, str):
                raise self.fail(f"{where}: expected a name, got {_show(item)}")
            if item == "-":
                if i + 1 >= len(items):
                    raise self.fail(f"{where}: '-' at the end without a type")
                type_name = items[i + 1]
                if not isinstance(type_name, str):
                    raise self.fail(f"{where}: {_show(type_name)} - (either ...) types are not supported")
                if not pending:
                    raise self.fail(f"{where}: '- {type_name}' with no names before it")
                out.extend(TypedName(n, type_name) for n in pending)
                pending = []
                i += 2
                continue
            if item.startswith("?") or item.startswith(":"):
                raise self.fail(f"{where}: {item} is not an object name")
            pending.append(item)
            i += 1
        out.extend(TypedName(n) for n in pending)
        return out

    def supertypes(self, type_name: str) -> frozenset[str]:
        found = self._supertypes.get(type_name)
        if found is None:
            found = frozenset(self.domain.supertypes(type_name))
            self._supertypes[type_name] = found
        return found

    def atom(self, expr: SExpr, where: str) -> Atom:
        if not isinstance(expr, list) or not expr or not isinstance(expr[0], str):
            raise self.fail(f"{where}: expected an atom like (pred obj ...), got {_show(expr)}")
        pred, args = expr[0], expr[1:]
        if not all(isinstance(a, str) for a in args):
            if pred in {"=", "<", ">", "<=", ">=", "increase", "decrease", "assign"}:
                raise self.fail(f"{where}: {_show(expr)} - numeric fluents are not supported")
            raise self.fail(f"{where}: {_show(expr)} - {pred} is not supported here (only atoms)")
        names = tuple(str(a) for a in args)
        if pred == EQUALITY:
            if len(names) != 2:
                raise self.fail(f"{where}: equality takes two terms, got {_show(expr)}")
            for n in names:
                if n not in self.object_types:
                    raise self.fail(f"{where}: unknown object {n} in {_show(expr)}")
            return Atom(pred, names)
        signature = self.signatures.get(pred)
        if signature is None:
            raise self.fail(f"{where}: unknown predicate {pred} in {_show(expr)}")
        if len(signature) != len(names):
            raise self.fail(f"{where}: {pred} takes {len(signature)} arguments, got {len(names)} in {_show(expr)}")
        for n, wanted in zip(names, signature, strict=True):
            actual = self.object_types.get(n)
            if actual is None:
                what = "variable" if n.startswith("?") else "unknown object"
                raise self.fail(f"{where}: {what} {n} in {_show(expr)}: declare it in :objects")
            if wanted != ROOT_TYPE and wanted not in self.supertypes(actual):
                raise self.fail(f"{where}: {n} is a {actual}, but {pred} wants a {wanted} in {_show(expr)}")
        return Atom(pred, names)

    def goal(self, expr: SExpr, where: str) -> tuple[Literal, ...]:
        parts: list[SExpr] = [expr]
        literals: set[Literal] = set()
        while parts:
            part = parts.pop()
            if isinstance(part, list) and part and part[0] == "and":
                parts.extend(part[1:])
                continue
            if isinstance(part, list) and part and part[0] == "not":
                if len(part) != 2:
                    raise self.fail(f"{where}: (not ...) takes one atom, got {_show(part)}")
                literals.add(Literal(self.goal_atom(part[1], where), positive=False))
                continue
            literals.add(Literal(self.goal_atom(part, where)))
        return tuple(sorted(literals))

    def goal_atom(self, expr: SExpr, where: str) -> Atom:
        constructs = {
            "or": "disjunction (or)",
            "imply": "implication (imply)",
            "forall": "universal quantifier (forall)",
            "exists": "existential quantifier (exists)",
            "not": "double negation",
            "and": "(and ...) under not",
        }
        if isinstance(expr, list) and expr and isinstance(expr[0], str) and expr[0] in constructs:
            raise self.fail(f"{where}: {constructs[expr[0]]} is not supported (only a conjunction of literals)")
        return self.atom(expr, where)


def _show(expr: SExpr) -> str:
    text = expr if isinstance(expr, str) else "(" + " ".join(_show(e) for e in expr) + ")"
    return text if len(text) <= 80 else text[:77] + "..."
