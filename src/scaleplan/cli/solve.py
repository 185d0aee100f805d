"""Solve a PDDL problem with one of the registered planners and validate the plan.

    scaleplan solve --domain household --problem problem.pddl --planner builtin

Exit codes: 0 a valid plan, 3 no plan (unsolvable, timeout, planner failure), 1 a plan that does not
validate (a planner bug), 2 bad input.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from rich.console import Console

from scaleplan.domains import load_domain
from scaleplan.errors import InputError, PlanningError
from scaleplan.pddl.parse import read_problem
from scaleplan.planners.registry import PLANNERS
from scaleplan.printable import MAX_MESSAGE_CHARS as LONG
from scaleplan.printable import markup_safe, printable
from scaleplan.validator import validate_plan


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--domain", required=True, help="a built-in domain name (household) or a PDDL domain file")
    parser.add_argument("--problem", required=True, type=Path, help="a PDDL problem file")
    parser.add_argument("--planner", choices=sorted(PLANNERS), default="builtin", help="default: builtin")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds (default 60)")


def run(args: argparse.Namespace) -> int:
    if not (math.isfinite(args.timeout) and args.timeout > 0):
        raise InputError(f"--timeout must be positive (a finite number of seconds), got {args.timeout:g}")
    domain = load_domain(args.domain)
    problem = read_problem(args.problem, domain)
    result = PLANNERS[args.planner].solve(domain, problem, timeout=args.timeout)
    console = Console(highlight=False, soft_wrap=True)
    console.print(f"[bold]{args.planner}[/bold] on {markup_safe(problem.name)}: {result.status.value} in "
                  f"{result.seconds:.3f} s - {markup_safe(result.message, LONG)}", markup=True)
    if not result.solved:
        raise PlanningError(f"{args.planner} found no plan for {problem.name}: {result.message}")
    for i, action in enumerate(result.plan):
        console.print(f"{i:4d}  {printable(action)}", markup=False)
    validation = validate_plan(domain, problem, result.plan)
    style = "green" if validation.valid else "red"
    console.print(f"[{style}]validation: {markup_safe(validation.message, LONG)}[/{style}]")
    return 0 if validation.valid else 1
