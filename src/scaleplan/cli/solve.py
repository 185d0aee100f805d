"""Solve a PDDL problem with one of the registered planners and validate the plan.

    scaleplan solve --domain household --problem problem.pddl --planner builtin

Exit codes: 0 a valid plan, 3 no plan (unsolvable, timeout, planner failure), 1 a plan that does not
validate (a planner bug), 2 bad input. --plan-file FILE writes the plan as Fast Downward's sas_plan.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from scaleplan.cli.output import stdout_console
from scaleplan.domains import load_domain
from scaleplan.errors import InputError, PlanningError
from scaleplan.pddl.parse import read_problem
from scaleplan.planners.fast_downward import sas_plan_text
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
    parser.add_argument("--plan-file", type=Path, default=None, metavar="FILE",
                        help="also write the plan there in Fast Downward's sas_plan form (scaleplan validate reads it)")


def run(args: argparse.Namespace) -> int:
    if not (math.isfinite(args.timeout) and args.timeout > 0):
        raise InputError(f"--timeout must be positive (a finite number of seconds), got {args.timeout:g}")
    domain = load_domain(args.domain)
    problem = read_problem(args.problem, domain)
    result = PLANNERS[args.planner].solve(domain, problem, timeout=args.timeout)
    console = stdout_console()
    console.print(f"[bold]{args.planner}[/bold] on {markup_safe(problem.name)}: {result.status.value} in "
                  f"{result.seconds:.3f} s - {markup_safe(result.message, LONG)}", markup=True)
    if not result.solved:
        raise PlanningError(f"{args.planner} found no plan for {problem.name}: {result.message}")
    for i, action in enumerate(result.plan):
        console.print(f"{i:4d}  {printable(action)}", markup=False)
    validation = validate_plan(domain, problem, result.plan)
    style = "green" if validation.valid else "red"
    console.print(f"[{style}]validation: {markup_safe(validation.message, LONG)}[/{style}]")
    if args.plan_file is not None:
        try:
            args.plan_file.write_text(sas_plan_text(result.plan), encoding="utf-8")
        except OSError as exc:
            raise InputError(f"cannot write --plan-file {args.plan_file}: {exc.strerror or exc}") from None
        console.print(printable(f"wrote {args.plan_file}"), markup=False)
    return 0 if validation.valid else 1
