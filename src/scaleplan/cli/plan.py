"""Turn an instruction into a validated multi-robot plan, and optionally run it.

Examples:
  scaleplan plan "Put the apple in the fridge and switch off the light"
  scaleplan plan "Slice the bread and toast it" --scene kitchen --robots 1,2 --execute
  scaleplan plan "Wash the mug" --llm openai:gpt-4o-mini --base-url http://localhost:8000/v1 --out out/

Robots: SMART-LLM ids ("1,2,3", needs --data-dir) or a YAML/JSON robots file; default: the built-in team.
Scenes: kitchen, living_room, bedroom, bathroom (built in), FloorPlanN (needs --data-dir), or a JSON file.
Exit codes: 0 planned (and executed, if asked, with every goal met); 2 bad input; 3 no plan found;
4 execution failed or goals unmet; 5 model backend unusable (unreachable, timing out, key missing);
6 part of the instruction was not understood or cannot be done in AI2-THOR (the rest was planned;
  --allow-partial makes this 0).
A model answer that is still wrong after its repair round is a failed stage: exit 3.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from scaleplan.cli.output import stdout_console
from scaleplan.errors import InputError
from scaleplan.llm.openai_backend import DEFAULT_TIMEOUT_S
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Stage
from scaleplan.pipeline.report import outcome_json, render_outcome, write_outputs
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.pipeline.translate import is_ithor_scene
from scaleplan.planners.registry import PLANNERS
from scaleplan.printable import markup_safe
from scaleplan.sim.thor import PLATFORMS

EXIT_NO_PLAN = 3
EXIT_EXECUTION = 4
EXIT_MODEL = 5
EXIT_PARTIAL = 6


def add_thor_platform(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--thor-platform", choices=PLATFORMS, default="auto",
                        help="with --sim thor: cloud (CloudRendering, headless with a GPU), x11 (needs DISPLAY), "
                             "or auto (default: x11 when DISPLAY is set)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("instruction", help="the task in plain English")
    parser.add_argument("--scene", default="kitchen", help="scene name or JSON file (default: kitchen)")
    parser.add_argument("--robots", default=None, help="SMART-LLM ids like 1,2,3 or a robots YAML/JSON file")
    parser.add_argument("--llm", default="offline", help="offline (default), openai:MODEL, or scripted:FILE")
    parser.add_argument("--base-url", default=None, help="OpenAI-compatible endpoint (default: $SCALEPLAN_BASE_URL)")
    parser.add_argument("--mode", choices=[m.value for m in Mode], default=Mode.VERIFIED.value,
                        help="verified (default): validate and repair; scale-plan: the paper's method as published")
    parser.add_argument("--filtering", choices=[f.value for f in Filtering], default=None,
                        help="graph (the paper's action-graph search; scale-plan's default), relevance (ours; "
                        "verified's default), none, or model-shallow (needs a model)")
    parser.add_argument("--planner", choices=sorted(PLANNERS), default="builtin",
                        help="planner for subtasks and repairs (default: builtin)")
    parser.add_argument("--tidy", action=argparse.BooleanOptionalAction, default=None,
                        help="tidy up after the task: switch off devices the plan switched on, close what it opened, "
                             "put instruments back, unless the instruction wants them so (default: on in verified "
                             "mode, off in scale-plan)")
    parser.add_argument("--execute", action="store_true", help="run the plan in the simulator and report the result")
    parser.add_argument("--sim", choices=["thorsim", "thor"], default="thorsim",
                        help="thorsim (default, our emulator) or thor (real AI2-THOR, needs scaleplan[thor])")
    add_thor_platform(parser)
    parser.add_argument("--no-force", action="store_true",
                        help="execute with forceAction=False (visibility and placement checks)")
    parser.add_argument("--out", type=Path, default=None,
                        help="write plan.json, plan.py, report.html, domain.pddl, problem.pddl, per-subtask "
                             "PDDL problems and plans, calls.jsonl and (with --execute) trace.jsonl here")
    parser.add_argument("--no-cache", action="store_true", help="do not read or write the model response cache")
    parser.add_argument("--llm-timeout", type=float, default=DEFAULT_TIMEOUT_S, metavar="S",
                        help=f"seconds one model call may take in all, retries included, however the server "
                             f"behaves (default {DEFAULT_TIMEOUT_S:g}; connecting gives up after 5 s)")
    parser.add_argument("--json", action="store_true", help="print the outcome as JSON instead of tables")
    parser.add_argument("--allow-partial", action="store_true",
                        help="exit 0 even when part of the instruction was not understood (default: exit 6)")


def exit_code(outcome: PlanOutcome, *, allow_partial: bool = False) -> int:
    """0 success, 3 no plan, 4 execution failed or goals unmet, 6 only part of the instruction understood."""
    if outcome.failure is not None:
        if outcome.failure.stage is Stage.EXECUTE:
            return EXIT_EXECUTION
        return EXIT_NO_PLAN
    if outcome.execution is not None:
        if outcome.score is not None and not outcome.score.complete:
            return EXIT_EXECUTION
        if outcome.execution.first_failure is not None:
            return EXIT_EXECUTION
    if outcome.proposal is not None and outcome.proposal.partial and not allow_partial:
        return EXIT_PARTIAL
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
        thor_platform=args.thor_platform,
        force_action=not args.no_force,
        use_cache=not args.no_cache,
        llm_timeout=args.llm_timeout,
        filtering=Filtering(args.filtering) if args.filtering else None,
        tidy=args.tidy,
    )
    outcome, _ = plan_instruction(request)
    return report(outcome, args.out, as_json=args.json, allow_partial=args.allow_partial)


def report(outcome: PlanOutcome, out: Path | None, *, as_json: bool, allow_partial: bool = False) -> int:
    """Write the files of ``--out`` (if given), print the outcome (text or JSON), return the exit code."""
    written = write_outputs(out, outcome) if out is not None else ()
    console = stdout_console()
    if as_json:
        console.print_json(json.dumps(outcome_json(outcome)))
    else:
        render_outcome(console, outcome)
        if written:
            console.print(f"[dim]wrote {', '.join(written)} to {markup_safe(out)}[/dim]")
            if "plan.py" in written and not is_ithor_scene(outcome.scene):
                console.print(f"plan.py is for scaleplan's built-in scene {markup_safe(outcome.scene)!r}, which real "
                              "AI2-THOR does not have: it cannot run on real AI2-THOR (plan on a FloorPlanN scene)")
    return exit_code(outcome, allow_partial=allow_partial)
