"""Filter a problem down to what some terminal actions need (Scale-Plan §III-A.1).

A household scene (the problem is built from it):

    scaleplan filter --domain ai2thor --scene kitchen \\
        --goal-actions "PutObject(Apple,Fridge); SwitchOff(LightSwitch)" --out filtered/

Any PDDL domain and problem (terminal actions are ground actions of the domain; an argument written
``?`` or ``?r`` is left open; without --goal-actions the problem's goal alone drives the search):

    scaleplan filter --domain fig2-domain.pddl --problem fig3-problem.pddl --goal-actions "pick(?r, obj1, loca)"

--mode graph (default) is the paper's backward search over the action graph; --mode relevance is ours,
the ground-atom closure (docs/action-graph-and-filtering.md). Prints the kept actions A_fil and objects
O_fil with counts against the full domain and problem; with ``--out DIR`` writes ``domain.pddl`` and
``problem.pddl`` there (ordinary PDDL any planner reads).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console

from scaleplan.cli.numbers import whole_number
from scaleplan.domains import load_domain
from scaleplan.domains.household import goal_for, ground_terminal_action, problem_from_scene
from scaleplan.errors import InputError
from scaleplan.files import write_files
from scaleplan.graph.filtering import FILTER_MODES, FilteredProblem, filter_problem
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Domain, Problem
from scaleplan.pddl.parse import read_problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.printable import MAX_MESSAGE_CHARS as LONG
from scaleplan.printable import markup_safe, printable
from scaleplan.robots import parse_team
from scaleplan.task import TerminalAction
from scaleplan.world.clutter import MAX_CLUTTER, add_clutter
from scaleplan.world.library import load_scene


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--domain", default="ai2thor",
                        help="a built-in domain (ai2thor/household; default ai2thor) or a PDDL domain file")
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--scene", help="a built-in scene (kitchen, ...), FloorPlanN, or a JSON file")
    source.add_argument("--problem", help="a PDDL problem file for --domain")
    parser.add_argument(
        "--goal-actions",
        default=None,
        metavar="ACTIONS",
        help='terminal actions separated by ";": skills over a scene, e.g. "PutObject(Apple,Fridge); '
        'SwitchOff(LightSwitch)", or ground actions of a PDDL domain, e.g. "(pick ?r obj1 loca)" or '
        '"pick(?, obj1, loca)"',
    )
    parser.add_argument("--mode", choices=FILTER_MODES, default="graph", help="default: graph (the paper's)")
    parser.add_argument("--robots", default=None, help="SMART-LLM robot ids like 1,2,3 or a team file (default team)")
    parser.add_argument("--clutter", type=whole_number, default=0, metavar="N", help="add N irrelevant objects first")
    parser.add_argument("--out", type=Path, default=None, metavar="DIR", help="write domain.pddl and problem.pddl")


def parse_ground_actions(spec: str) -> list[GroundAction]:
    """``"(pick ?r obj1 loca); place(?, obj1, locb)"`` -> ground actions (names lower-cased, as PDDL reads them).

    >>> [str(a) for a in parse_ground_actions("(pick ?r obj1 locA); Place(?, obj1, locB)")]
    ['(pick ?r obj1 loca)', '(place ? obj1 locb)']
    """
    actions = []
    for part in (p.strip() for p in spec.split(";")):
        if not part:
            continue
        if part.startswith("(") and part.endswith(")"):
            words = part[1:-1].split()
        elif part.endswith(")") and "(" in part:
            name, _, rest = part[:-1].partition("(")
            words = [name.strip(), *(w.strip() for w in rest.split(",") if w.strip())]
        else:
            words = part.split()
        if not words or not all(words):
            raise InputError(f"cannot read the ground action {part!r}: write (name arg ...) or name(arg, ...)")
        actions.append(GroundAction(words[0].lower(), tuple(w.lower() for w in words[1:])))
    return actions


def run(args: argparse.Namespace) -> int:
    domain = load_domain(args.domain)
    console = Console(highlight=False, soft_wrap=True)
    if args.problem is not None:
        result = _filter_pddl(args, domain, console)
        names: dict[str, str] = {}
    else:
        result, names = _filter_scene(args, domain, console)
    m = markup_safe
    console.print(f"[bold]goal:[/bold] {m(' '.join(str(g) for g in result.problem.goal), LONG) or '-'}", markup=True)
    console.print(f"[bold]graph search[/bold] (backward DFS): {m(', '.join(result.graph_actions), LONG) or '-'}",
                  markup=True)
    console.print(
        f"[bold]A_fil[/bold] ({result.mode}) {len(result.kept_actions)}/{result.full_action_count} actions "
        f"({result.action_ratio:.1%}): {m(', '.join(result.kept_actions), LONG)}",
        markup=True,
    )
    console.print(
        f"[bold]O_fil[/bold] ({result.mode}) {len(result.relevant_objects)}/{result.full_object_count} objects "
        f"({result.object_ratio:.1%}):",
        markup=True,
    )
    for name in result.relevant_objects:
        console.print(printable(f"  {name} ({names[name]})" if name in names else f"  {name}"), markup=False)
    if args.out is not None:
        try:
            write_files(args.out, {"domain.pddl": domain_to_pddl(result.domain),
                                   "problem.pddl": problem_to_pddl(result.problem)})
        except OSError as exc:
            raise InputError(f"cannot write to {args.out}: {exc.strerror or exc}") from None
        console.print(printable(f"wrote {args.out / 'domain.pddl'} and {args.out / 'problem.pddl'}"), markup=False)
    return 0


def _filter_pddl(args: argparse.Namespace, domain: Domain, console: Console) -> FilteredProblem:
    if args.clutter or args.robots is not None:
        raise InputError("--clutter and --robots are for --scene; a PDDL problem already lists its objects")
    problem: Problem = read_problem(args.problem, domain)
    terminal = parse_ground_actions(args.goal_actions or "")
    if args.goal_actions is not None and not terminal:
        raise InputError("--goal-actions is empty: give ground actions like (pick ?r obj1 loca)")
    if not terminal and not problem.goal:
        raise InputError("the problem has no goal: give --goal-actions")
    console.print(f"[bold]terminal actions:[/bold] {markup_safe('; '.join(str(t) for t in terminal), LONG) or '-'}",
                  markup=True)
    return filter_problem(domain, problem, terminal, mode=args.mode)


def _filter_scene(args: argparse.Namespace, domain: Domain, console: Console) -> tuple[FilteredProblem, dict[str, str]]:
    if domain.name != "household":
        raise InputError(f"--scene builds problems for the household domain; for {domain.name} give --problem FILE")
    if args.clutter < 0:
        raise InputError(f"--clutter must be 0 or more, got {args.clutter}")
    if args.clutter > MAX_CLUTTER:
        raise InputError(f"--clutter must be at most {MAX_CLUTTER}, got {args.clutter}")
    if args.goal_actions is None:
        raise InputError("--scene needs --goal-actions, e.g. \"PutObject(Apple,Fridge)\"")
    scene = load_scene(args.scene)
    if args.clutter:
        scene = add_clutter(scene, args.clutter, seed=0)
    team = parse_team(args.robots)
    hp = problem_from_scene(scene, team)
    actions = TerminalAction.parse_many(args.goal_actions)
    if not actions:
        raise InputError("--goal-actions is empty: give actions like PutObject(Apple,Fridge)")
    terminal = [ground_terminal_action(hp, scene, a) for a in actions]
    goal = goal_for(hp, terminal)
    console.print(f"[bold]terminal actions:[/bold] {markup_safe('; '.join(str(t) for t in terminal), LONG)}",
                  markup=True)
    return filter_problem(domain, hp.problem, terminal, goal, mode=args.mode), dict(hp.object_ids)
