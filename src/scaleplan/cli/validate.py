"""Check a plan against a PDDL domain and problem, and say what breaks, in words.

Examples:
  scaleplan validate --domain out/domain.pddl --problem out/problem.pddl --plan out/plan.json
  scaleplan validate --domain household --problem problem.pddl --plan sas_plan

The plan is scaleplan's plan.json (its PDDL actions, replayed in time order; actions sharing a time index
are independent in a valid schedule, so any order of them gives the same state) or Fast Downward's
sas_plan form: one ground action a line, "(pickupobject robot1 apple_1 ...)", ";" lines are comments.
Exit codes: 0 the plan is valid and reaches the goal; 1 it is not; 2 bad input.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from scaleplan.cli.output import stdout_console
from scaleplan.domains import load_domain
from scaleplan.errors import InputError
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.parse import read_problem
from scaleplan.pipeline.translate import read_plan_document
from scaleplan.planners.fast_downward import parse_sas_plan
from scaleplan.validator import validate_plan


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--domain", required=True, help="a built-in domain name (household) or a PDDL domain file")
    parser.add_argument("--problem", required=True, type=Path, help="a PDDL problem file")
    parser.add_argument("--plan", required=True, type=Path, help="plan.json (from scaleplan plan --out) or sas_plan")


def read_any_plan(path: Path) -> tuple[GroundAction, ...]:
    """The ground actions of a plan.json (in time order) or of a sas_plan file."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}") from None
    if text.lstrip().startswith("{"):
        try:
            document = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputError(f"{path} is not valid JSON ({exc.msg}, line {exc.lineno})") from None
        saved = read_plan_document(document, str(path))
        if not saved.pddl_plan:
            raise InputError(f"{path} has no PDDL actions (pddl_plan): it was written by an older scaleplan; "
                             "plan again with --out")
        return tuple(action for _, action in sorted(saved.pddl_plan, key=lambda timed: timed[0]))
    try:
        return parse_sas_plan(text)
    except ValueError as exc:
        raise InputError(f"{path}: not a sas_plan file ({exc}); expected one '(action arg ...)' a line") from None


def run(args: argparse.Namespace) -> int:
    domain = load_domain(args.domain)
    problem = read_problem(args.problem, domain)
    plan = read_any_plan(args.plan)
    result = validate_plan(domain, problem, plan)
    console = stdout_console()
    style = "green" if result.valid else "red"
    console.print(f"[{style}]{args.plan}: {result.message}[/{style}]")
    return 0 if result.valid else 1
