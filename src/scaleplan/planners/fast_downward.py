"""Fast Downward, run through the driver that the ``up-fast-downward`` package ships.

The driver is started with this Python interpreter in a fresh temporary directory
(domain.pddl, problem.pddl, sas_plan); unified-planning is not needed. The whole
process group is killed when the timeout passes, so a call never hangs.

Exit codes (https://www.fast-downward.org/latest/documentation/exit-codes/) map to
:class:`PlanStatus`: 0-3 with a plan file SOLVED; 10-13 UNSOLVABLE (12,
"search incomplete", only for incomplete searches); 21/23/24 and our own kill
TIMEOUT; 20/22 (out of memory), 30-37 (critical or input errors) ERROR.
"""

from __future__ import annotations

import contextlib
import importlib.util
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Domain, Problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.planners.reachability import supported_schemas
from scaleplan.planners.result import PlanResult, PlanStatus

_UNSOLVABLE = {10: "the translator proved the task unsolvable", 11: "search proved the task unsolvable",
               12: "search exhausted without a plan (incomplete search)",
               13: "no plan within the cost bound"}
_TIMEOUT = {21: "translator ran out of time", 23: "search ran out of time", 24: "search ran out of time and memory"}
_ERROR = {20: "translator ran out of memory", 22: "search ran out of memory", 30: "translator crashed",
          31: "translator rejected the input", 32: "search crashed", 33: "search rejected its input",
          34: "search does not support this task (e.g. its requirements)", 35: "driver crashed",
          36: "driver rejected its input", 37: "driver does not support this"}


def driver_path() -> Path | None:
    """``fast-downward.py`` inside the installed ``up_fast_downward`` package, or None when not installed.

    Found without importing the package (its ``__init__`` needs unified-planning).
    """
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for location in spec.submodule_search_locations:
        candidate = Path(location) / "downward" / "fast-downward.py"
        if candidate.is_file():
            return candidate
    return None


_DRIVER_CHATTER = ("INFO", "translate exit code", "search exit code", "Driver aborting", "Remove intermediate")


def _tail(text: str, lines: int = 3) -> str:
    """The last lines of the planner's output that are not the driver's own progress notes."""
    kept = [line.strip() for line in text.splitlines() if line.strip() and not line.startswith(_DRIVER_CHATTER)]
    return " | ".join(kept[-lines:])


def parse_sas_plan(text: str) -> tuple[GroundAction, ...]:
    """The actions of a ``sas_plan`` file (``;`` lines are comments such as the cost).

    >>> parse_sas_plan("(pick robot1 apple)\\n(put robot1 apple fridge)\\n; cost = 2 (unit cost)\\n")
    (GroundAction(name='pick', args=('robot1', 'apple')), GroundAction(name='put', args=('robot1', 'apple', 'fridge')))
    """
    return tuple(GroundAction.parse(line) for line in text.splitlines() if line.strip() and not line.startswith(";"))


def sas_plan_text(plan: Sequence[GroundAction]) -> str:
    """A plan in Fast Downward's ``sas_plan`` form (what :func:`parse_sas_plan` reads).

    >>> print(sas_plan_text([GroundAction("pick", ("robot1", "apple"))]), end="")
    (pick robot1 apple)
    ; cost = 1 (unit cost)
    """
    return "".join(f"{a}\n" for a in plan) + f"; cost = {len(plan)} (unit cost)\n"


def run_fast_downward(domain_text: str, problem_text: str, *, driver_options: tuple[str, ...] = (),
                      search_options: tuple[str, ...] = (), timeout: float = 60.0) -> PlanResult:
    """Run the driver on PDDL text.

    ``driver_options`` go before the input files (``("--alias", "lama-first")``), ``search_options`` after
    them (``("--search", "astar(lmcut())")``).
    """
    start = time.monotonic()
    driver = driver_path()
    if driver is None:
        return PlanResult(PlanStatus.ERROR, (), "Fast Downward is not installed: pip install up-fast-downward")
    with tempfile.TemporaryDirectory(prefix="scaleplan-fd-") as tmp:
        work = Path(tmp)
        (work / "domain.pddl").write_text(domain_text)
        (work / "problem.pddl").write_text(problem_text)
        command = [sys.executable, str(driver), *driver_options, "--plan-file", "sas_plan", "domain.pddl",
                   "problem.pddl", *search_options]
        proc = subprocess.Popen(command, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                start_new_session=True)
        try:
            out, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            _kill_group(proc)
            return PlanResult(PlanStatus.TIMEOUT, (), f"Fast Downward did not finish within {timeout:g} s",
                              time.monotonic() - start)
        seconds = time.monotonic() - start
        code = proc.returncode
        plan_file = work / "sas_plan"
        if code in (0, 1, 2, 3) and plan_file.is_file():
            try:
                plan = parse_sas_plan(plan_file.read_text())
            except ValueError as exc:
                return PlanResult(PlanStatus.ERROR, (), f"unreadable sas_plan: {exc}", seconds)
            return PlanResult(PlanStatus.SOLVED, plan, f"plan of {len(plan)} actions", seconds)
    detail = _tail(err) or _tail(out)
    if code in _UNSOLVABLE:
        return PlanResult(PlanStatus.UNSOLVABLE, (), f"{_UNSOLVABLE[code]} (exit {code})", seconds)
    if code in _TIMEOUT:
        return PlanResult(PlanStatus.TIMEOUT, (), f"{_TIMEOUT[code]} (exit {code})", seconds)
    what = _ERROR.get(code, "Fast Downward failed")
    return PlanResult(PlanStatus.ERROR, (), f"{what} (exit {code}): {detail}" if detail else f"{what} (exit {code})",
                      seconds)


def _kill_group(proc: subprocess.Popen[str]) -> None:
    """Kill the driver and the translator/search processes it started (one session, one group)."""
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)
    proc.communicate()


class FastDownwardPlanner:
    """Fast Downward with fixed options: ``FastDownwardPlanner(("--alias", "lama-first"))`` or
    ``FastDownwardPlanner(search_options=("--search", "astar(lmcut())"))``."""

    def __init__(self, driver_options: tuple[str, ...] = (), search_options: tuple[str, ...] = ()) -> None:
        self.driver_options = driver_options
        self.search_options = search_options

    def __repr__(self) -> str:
        return f"FastDownwardPlanner({self.driver_options!r}, {self.search_options!r})"

    def solve(self, domain: Domain, problem: Problem, *, timeout: float = 60.0) -> PlanResult:
        start = time.monotonic()
        domain_text, problem_text = domain_to_pddl(supported_schemas(domain, problem)), problem_to_pddl(problem)
        remaining = max(timeout - (time.monotonic() - start), 0.01)
        result = run_fast_downward(domain_text, problem_text, driver_options=self.driver_options,
                                   search_options=self.search_options, timeout=remaining)
        return PlanResult(result.status, result.plan, result.message, time.monotonic() - start)
