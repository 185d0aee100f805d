"""Filter a scene down to what some terminal actions need (Scale-Plan §III-A.1).

    scaleplan filter --domain ai2thor --scene kitchen \\
        --goal-actions "PutObject(Apple,Fridge); SwitchOff(LightSwitch)" --out filtered/

Prints the kept actions A_fil and objects O_fil with counts against the full domain and scene; with
``--out DIR`` writes ``domain.pddl`` and ``problem.pddl`` there (ordinary PDDL any planner reads).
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
from scaleplan.graph.filtering import filter_problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.printable import MAX_MESSAGE_CHARS as LONG
from scaleplan.printable import markup_safe, printable
from scaleplan.robots import parse_team
from scaleplan.task import TerminalAction
from scaleplan.world.clutter import MAX_CLUTTER, add_clutter
from scaleplan.world.library import load_scene


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--domain", default="ai2thor", help="the household domain (ai2thor/household; default ai2thor)")
    parser.add_argument("--scene", required=True, help="a built-in scene (kitchen, ...), FloorPlanN, or a JSON file")
    parser.add_argument(
        "--goal-actions",
        required=True,
        metavar="ACTIONS",
        help='terminal actions separated by ";", e.g. "PutObject(Apple,Fridge); SwitchOff(LightSwitch)"',
    )
    parser.add_argument("--robots", default=None, help="SMART-LLM robot ids like 1,2,3 or a team file (default team)")
    parser.add_argument("--clutter", type=whole_number, default=0, metavar="N", help="add N irrelevant objects first")
    parser.add_argument("--out", type=Path, default=None, metavar="DIR", help="write domain.pddl and problem.pddl")


def run(args: argparse.Namespace) -> int:
    domain = load_domain(args.domain)
    if domain.name != "household":
        raise InputError(f"filter builds problems from scenes for the household domain; {domain.name} is not it")
    if args.clutter < 0:
        raise InputError(f"--clutter must be 0 or more, got {args.clutter}")
    if args.clutter > MAX_CLUTTER:
        raise InputError(f"--clutter must be at most {MAX_CLUTTER}, got {args.clutter}")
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
    result = filter_problem(domain, hp.problem, terminal, goal)
    console = Console(highlight=False, soft_wrap=True)
    m = markup_safe
    console.print(f"[bold]terminal actions:[/bold] {m('; '.join(str(t) for t in terminal), LONG)}", markup=True)
    console.print(f"[bold]goal:[/bold] {m(' '.join(str(g) for g in result.problem.goal), LONG) or '-'}",
                  markup=True)
    console.print(
        f"[bold]A_fil[/bold] {len(result.kept_actions)}/{result.full_action_count} actions "
        f"({result.action_ratio:.1%}): {m(', '.join(result.kept_actions), LONG)}",
        markup=True,
    )
    shown = [f"{o} ({hp.object_ids.get(o, o)})" for o in result.relevant_objects]
    console.print(
        f"[bold]O_fil[/bold] {len(result.relevant_objects)}/{result.full_object_count} objects "
        f"({result.object_ratio:.1%}):",
        markup=True,
    )
    for line in shown:
        console.print(f"  {printable(line)}", markup=False)
    if args.out is not None:
        try:
            write_files(args.out, {"domain.pddl": domain_to_pddl(result.domain),
                                   "problem.pddl": problem_to_pddl(result.problem)})
        except OSError as exc:
            raise InputError(f"cannot write to {args.out}: {exc.strerror or exc}") from None
        console.print(printable(f"wrote {args.out / 'domain.pddl'} and {args.out / 'problem.pddl'}"), markup=False)
    return 0
