"""Run a saved plan (plan.json from scaleplan plan --out) again in a simulator and score it.

Examples:
  scaleplan plan "Put the apple in the fridge" --out out/ && scaleplan execute out/plan.json
  scaleplan execute out/plan.json --sim thor --thor-platform cloud --out replay/

The scene is loaded as the plan names it (built-in, FloorPlanN with --data-dir, or a scene file), the team
from the robots the plan lists, and the result is scored against the plan's goal entries.
Exit codes: 0 every step succeeded and every goal is met; 2 bad input (not a readable plan);
4 a step failed or a goal is unmet.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from scaleplan.cli.plan import add_thor_platform, report
from scaleplan.pipeline.replay import execute_saved


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("plan", type=Path, help="a plan.json written by scaleplan plan --out")
    parser.add_argument("--sim", choices=["thorsim", "thor"], default="thorsim",
                        help="thorsim (default, our emulator) or thor (real AI2-THOR, needs scaleplan[thor])")
    add_thor_platform(parser)
    parser.add_argument("--no-force", action="store_true",
                        help="execute with forceAction=False (visibility and placement checks)")
    parser.add_argument("--out", type=Path, default=None, help="write trace.jsonl and report.html here")
    parser.add_argument("--json", action="store_true", help="print the outcome as JSON instead of text")


def run(args: argparse.Namespace) -> int:
    outcome = execute_saved(args.plan, sim=args.sim, thor_platform=args.thor_platform,
                            force_action=not args.no_force)
    return report(outcome, args.out, as_json=args.json)
