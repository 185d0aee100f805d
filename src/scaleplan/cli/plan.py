"""Turn an instruction into a validated multi-robot plan, and optionally run it.

Examples:
  scaleplan plan "Put the apple in the fridge and switch off the light"
  scaleplan plan "Slice the bread and toast it" --scene kitchen --robots 1,2 --execute
  scaleplan plan "Wash the mug" --llm openai:gpt-4o-mini --base-url http://localhost:8000/v1 --out out/

Robots: SMART-LLM ids ("1,2,3", needs --data-dir) or a YAML/JSON robots file; default: the built-in team.
Scenes: kitchen, living_room, bedroom, bathroom (built in), FloorPlanN (needs --data-dir), or a JSON file.
Exit codes: 0 planned (and executed, if asked, with every goal met); 2 bad input; 3 no plan found;
4 execution failed or goals unmet; 5 model backend unusable (unreachable, timing out, key missing).
A model answer that is still wrong after its repair round is a failed stage: exit 3.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from rich.console import Console

from scaleplan.errors import InputError
from scaleplan.llm.openai_backend import DEFAULT_TIMEOUT_S
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Stage
from scaleplan.pipeline.report import outcome_json, render_outcome, write_outputs
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.planners.registry import PLANNERS
from scaleplan.printable import markup_safe

EXIT_NO_PLAN = 3
EXIT_EXECUTION = 4
EXIT_MODEL = 5


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("instruction", help="the task in plain English")
    parser.add_argument("--scene", default="kitchen", help="scene name or JSON file (default: kitchen)")
    parser.add_argument("--robots", default=None, help="SMART-LLM ids like 1,2,3 or a robots YAML/JSON file")
    parser.add_argument("--llm", default="offline", help="offline (default), openai:MODEL, or scripted:FILE")
    parser.add_argument("--base-url", default=None, help="OpenAI-compatible endpoint (default: $SCALEPLAN_BASE_URL)")
    parser.add_argument("--mode", choices=[m.value for m in Mode], default=Mode.VERIFIED.value,
                        help="verified (default): validate and repair; scale-plan: the paper's method as published")
    parser.add_argument("--planner", choices=sorted(PLANNERS), default="builtin",
                        help="planner for subtasks and repairs (default: builtin)")
    parser.add_argument("--execute", action="store_true", help="run the plan in the simulator and report the result")
    parser.add_argument("--sim", choices=["thorsim", "thor"], default="thorsim",
                        help="thorsim (default, our emulator) or thor (real AI2-THOR, needs scaleplan[thor])")
    parser.add_argument("--no-force", action="store_true",
                        help="execute with forceAction=False (visibility and placement checks)")
    parser.add_argument("--out", type=Path, default=None,
                        help="write plan.json, plan.py, domain.pddl, problem.pddl, calls.jsonl here")
    parser.add_argument("--no-cache", action="store_true", help="do not read or write the model response cache")
    parser.add_argument("--llm-timeout", type=float, default=DEFAULT_TIMEOUT_S, metavar="S",
                        help=f"seconds one model call may take in all, retries included, however the server "
                             f"behaves (default {DEFAULT_TIMEOUT_S:g}; connecting gives up after 5 s)")
    parser.add_argument("--json", action="store_true", help="print the outcome as JSON instead of tables")


def exit_code(outcome: PlanOutcome) -> int:
    if outcome.failure is not None:
        if outcome.failure.stage is Stage.EXECUTE:
            return EXIT_EXECUTION
        return EXIT_NO_PLAN
    if outcome.execution is not None:
        if outcome.score is not None and not outcome.score.complete:
            return EXIT_EXECUTION
        if outcome.execution.first_failure is not None:
            return EXIT_EXECUTION
    return 0


def run(args: argparse.Namespace) -> int:
    if not args.instruction.strip():
        raise InputError('the instruction is empty: give the task in plain English, e.g. "Switch off the light"')
    if not (math.isfinite(args.llm_timeout) and args.llm_timeout > 0):
        raise InputError(f"--llm-timeout must be positive (a finite number of seconds), got {args.llm_timeout:g}")
    request = PlanRequest(
        instruction=args.instruction,
        scene=args.scene,
        robots=args.robots,
        llm=args.llm,
        base_url=args.base_url,
        mode=Mode(args.mode),
        planner=args.planner,
        execute=args.execute,
        sim=args.sim,
        force_action=not args.no_force,
        use_cache=not args.no_cache,
        llm_timeout=args.llm_timeout,
    )
    outcome, artefacts = plan_instruction(request)
    if args.out is not None:
        write_outputs(args.out, outcome, artefacts)
    console = Console()
    if args.json:
        console.print_json(json.dumps(outcome_json(outcome)))
    else:
        render_outcome(console, outcome)
        if args.out is not None:
            console.print(f"[dim]wrote {', '.join(sorted(artefacts))} to {markup_safe(args.out)}[/dim]")
    return exit_code(outcome)
