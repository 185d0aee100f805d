"""Scaling in every direction: clutter objects, goals, team size. A script, not a test:

    .venv/bin/python benchmarks/scaling.py                          # all three tables
    .venv/bin/python benchmarks/scaling.py --tables clutter --sizes 0 100 --fd-timeout 60

1. Clutter (built-in kitchen + N seeded irrelevant objects, goal ``PutObject(Apple, Fridge)``, default team):
   Fast Downward lama-first on the full problem and on the filtered problem, against our pipeline on the
   filtered problem (filter + ground + plan with the built-in planner). Fast Downward gets the same
   task-scoped household problem we plan on, with the schemas no initial fact supports removed (an encoding
   it can exploit). "build" is scene -> PDDL problem, which neither column includes. "ops" is Fast Downward's
   translator count for its columns, our grounder's for ours. Memory is the peak resident size of the process
   (Fast Downward's translator and search; ours includes the Python interpreter and scaleplan itself).
2. Goals (the kitchen with 24 extra counters, an object on each of them and N = 1000 clutter objects; g
   independent "put object k on empty counter k" goals): the pipeline's compute time per stage (the
   propose stage is given, not read from text) and the allocation's gap to its lower bound.
3. Team size (the same scene, 4 goals; teams of the default team's three robot kinds, repeated). Teams larger
   than AI2-THOR's agent limit get no plan.json (the translate stage refuses them), so their totals stop there.

Beside each table: the growth exponent k of a least-squares fit time ~ x^k over its rows.
Times are CPU seconds (the clutter table; Fast Downward's are its translator's and search's), which a
loaded machine does not inflate; the goals and teams tables give the pipeline's per-stage wall times and
the total in both. Medians over ``--repeats`` runs (Fast Downward: one run per size).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from scaleplan.domains import load_domain
from scaleplan.domains.household import goal_for, ground_terminal_action, problem_from_scene, scoped_to_task, with_goal
from scaleplan.graph.action_graph import action_graph
from scaleplan.graph.filtering import filter_problem
from scaleplan.pddl.model import Domain, Problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.pipeline.outcome import Proposal, Stage
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.planners.fast_downward import driver_path
from scaleplan.planners.grounding import ground
from scaleplan.planners.reachability import supported_schemas
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.robots import DEFAULT_TEAM, Robot, Team
from scaleplan.sim.thorsim.simulator import MAX_AGENTS
from scaleplan.task import TerminalAction
from scaleplan.validator import validate_plan
from scaleplan.world.clutter import add_clutter
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene, SceneObject

STAGES = ("filter", "decompose", "allocate", "integrate", "validate")

# Runs the Fast Downward driver and reports the peak resident size of its descendants (translator, search).
_FD_WRAPPER = """
import resource, subprocess, sys
proc = subprocess.run(sys.argv[1:], capture_output=True, text=True)
sys.stdout.write(proc.stdout)
usage = resource.getrusage(resource.RUSAGE_CHILDREN)
sys.stderr.write(f"@@ exit {proc.returncode} maxrss_kb {usage.ru_maxrss} cpu_s {usage.ru_utime + usage.ru_stime}\\n")
"""


@dataclass(frozen=True)
class FDRun:
    seconds: float
    """CPU seconds of the driver's translator and search (wall seconds when it timed out)."""
    solved: bool
    operators: int | None
    peak_mb: float | None
    timed_out: bool = False

    def cell(self, timeout: float) -> str:
        if self.timed_out:
            return f"> {timeout:g} s wall"
        return f"{self.seconds:.2f} s" if self.solved else "no plan"


def run_fd(domain: Domain, problem: Problem, timeout: float) -> FDRun:
    """Fast Downward lama-first on ``problem``: wall time, its operator count and peak memory."""
    driver = driver_path()
    if driver is None:
        raise SystemExit("Fast Downward is not installed: pip install up-fast-downward")
    with tempfile.TemporaryDirectory(prefix="scaling-fd-") as tmp:
        Path(tmp, "domain.pddl").write_text(domain_to_pddl(supported_schemas(domain, problem)))
        Path(tmp, "problem.pddl").write_text(problem_to_pddl(problem))
        command = [sys.executable, "-c", _FD_WRAPPER, sys.executable, str(driver), "--alias", "lama-first",
                   "--plan-file", "sas_plan", "domain.pddl", "problem.pddl"]
        start = time.perf_counter()
        proc = subprocess.Popen(command, cwd=tmp, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                start_new_session=True)
        try:
            out, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
            return FDRun(timeout, False, None, None, timed_out=True)
        seconds = time.perf_counter() - start
        solved = Path(tmp, "sas_plan").is_file()
    ops = re.search(r"Translator operators: (\d+)", out)
    rss = re.search(r"maxrss_kb (\d+) cpu_s ([0-9.]+)", err)
    cpu = float(rss.group(2)) if rss else seconds
    return FDRun(cpu, solved, int(ops.group(1)) if ops else None, int(rss.group(1)) / 1024 if rss else None)


def fit_exponent(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    """k of the least-squares fit log y = k log x + c (None with fewer than two usable points)."""
    points = [(math.log(x), math.log(y)) for x, y in zip(xs, ys, strict=True) if x > 0 and y > 0]
    if len(points) < 2:
        return None
    mx = statistics.fmean(p[0] for p in points)
    my = statistics.fmean(p[1] for p in points)
    sxx = sum((p[0] - mx) ** 2 for p in points)
    return sum((p[0] - mx) * (p[1] - my) for p in points) / sxx if sxx else None


def _exponent(label: str, xs: Sequence[float], ys: Sequence[float]) -> str:
    k = fit_exponent(xs, ys)
    return f"  fitted exponent, {label}: " + ("n/a" if k is None else f"{k:.2f}")


def _linear(xs: Sequence[float], ys: Sequence[float]) -> str:
    """``a + b N`` by least squares, with R² (a linear count has R² near 1)."""
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / sxx
    a = my - b * mx
    total = sum((y - my) ** 2 for y in ys)
    residual = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys, strict=True))
    r2 = 1 - residual / total if total else 1.0
    return f"{a:.0f} + {b:.1f} N (R² = {r2:.4f})"


def _median(values: Sequence[float]) -> float:
    return statistics.median(values) if values else float("nan")


def _peak_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


# ---------------------------------------------------------------- 1. clutter
def _ours_on_clutter(n: int, repeats: int) -> dict[str, object]:
    """Our side for one clutter size, in a fresh process so that its peak memory is its own."""
    domain = load_domain("household")
    action_graph(domain)  # built once per domain and cached
    scene = add_clutter(load_scene("kitchen"), n, seed=0)
    actions = TerminalAction.parse_many("PutObject(Apple, Fridge)")
    builds, filters, plans = [], [], []
    for _ in range(repeats):
        start = time.process_time()
        hp = problem_from_scene(scene, DEFAULT_TEAM)
        terminal = [ground_terminal_action(hp, scene, a) for a in actions]
        hp = with_goal(hp, goal_for(hp, terminal))
        named = {a for t in terminal for a in t.args} | {a for lit in hp.problem.goal for a in lit.atom.args}
        hp = scoped_to_task(hp, named)
        built = time.process_time()
        filtered = filter_problem(domain, hp.problem, terminal, hp.problem.goal)
        done_filter = time.process_time()
        result = PLANNERS["builtin"].solve(filtered.domain, filtered.problem, timeout=120)
        done = time.process_time()
        builds.append(built - start)
        filters.append(done_filter - built)
        plans.append(done - done_filter)
    valid = result.status is PlanStatus.SOLVED and validate_plan(domain, hp.problem, result.plan).valid
    return {"objects": len(hp.problem.objects), "kept": len(filtered.relevant_objects),
            "build": _median(builds), "filter": _median(filters), "plan": _median(plans),
            "ops": len(ground(filtered.domain, filtered.problem).operators), "valid": valid, "peak_mb": _peak_mb(),
            "full_pddl": [domain_to_pddl(domain), problem_to_pddl(hp.problem)],
            "filtered_pddl": [domain_to_pddl(filtered.domain), problem_to_pddl(filtered.problem)]}


def _in_child(kind: str, value: int, repeats: int, clutter: int = 0) -> dict[str, object]:
    command = [sys.executable, __file__, "--child", kind, str(value), "--repeats", str(repeats),
               "--goal-clutter", str(clutter)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} {value} failed:\n{done.stderr}")
    return json.loads(done.stdout)  # type: ignore[no-any-return]


def clutter_table(sizes: Sequence[int], repeats: int, fd_timeout: float, fd_max_n: int) -> None:
    from scaleplan.pddl.parse import parse_domain, parse_problem

    print("\n1. Clutter: built-in kitchen + N objects, goal PutObject(Apple, Fridge), default team of 3")
    header = (f"{'N':>6} {'|O|':>6} {'kept':>5} {'build ms':>9} {'ours ms':>8} {'ours ops':>8} {'ours MB':>8} "
              f"{'FD filtered':>12} {'FD-f ops':>8} {'FD full':>10} {'FD ops':>8} {'FD MB':>7} {'FD full/ours':>12}"
              "  valid")
    print(header)
    print("-" * len(header))
    rows = []
    for n in sizes:
        ours = _in_child("clutter", n, repeats)
        full_d, full_p = ours["full_pddl"]  # type: ignore[misc]
        filt_d, filt_p = ours["filtered_pddl"]  # type: ignore[misc]
        fd_domain = parse_domain(filt_d)
        fd_filtered = run_fd(fd_domain, parse_problem(filt_p, fd_domain), fd_timeout)
        fd_full = None
        if n <= fd_max_n:
            full_domain = parse_domain(full_d)
            fd_full = run_fd(full_domain, parse_problem(full_p, full_domain), fd_timeout)
        ours_s = float(ours["filter"]) + float(ours["plan"])  # type: ignore[arg-type]
        ratio = "" if fd_full is None or fd_full.timed_out else f"{fd_full.seconds / ours_s:.0f}x"
        if fd_full is not None and fd_full.timed_out:
            ratio = f"> {fd_timeout / ours_s:.0f}x"
        rows.append((n, int(ours["objects"]), float(ours["build"]), ours_s,  # type: ignore[arg-type]
                     int(ours["ops"]), fd_full))  # type: ignore[arg-type]
        print(f"{n:>6} {ours['objects']:>6} {ours['kept']:>5} {float(ours['build']) * 1e3:>9.1f} "  # type: ignore[arg-type]
              f"{ours_s * 1e3:>8.1f} {ours['ops']:>8} {float(ours['peak_mb']):>8.0f} "  # type: ignore[arg-type]
              f"{fd_filtered.cell(fd_timeout):>12} {fd_filtered.operators or '':>8} "
              f"{fd_full.cell(fd_timeout) if fd_full else 'not run':>10} "
              f"{(fd_full.operators or '') if fd_full else '':>8} "
              f"{(f'{fd_full.peak_mb:.0f}' if fd_full and fd_full.peak_mb else ''):>7} {ratio:>12}  "
              f"{'yes' if ours['valid'] and fd_filtered.solved else 'NO'}")
        sys.stdout.flush()
    grown = [r for r in rows if r[0] > 0]  # the growth in clutter: rows with N > 0, x = |O|
    objects = [r[1] for r in grown]
    print(_exponent("build time in |O| (N > 0)", objects, [r[2] for r in grown]))
    print(_exponent("ours (filter + ground + plan) in |O| (N > 0)", objects, [r[3] for r in grown]))
    fd_rows = [(r[0], r[1], r[5]) for r in grown if r[5] is not None and not r[5].timed_out]
    print(_exponent("FD full time in |O| (N > 0)", [r[1] for r in fd_rows], [r[2].seconds for r in fd_rows]))
    counted = [(r[0], r[5].operators) for r in rows if r[5] is not None and r[5].operators]
    if len(counted) >= 2:
        print("  FD full operators: " + _linear([float(n) for n, _ in counted], [float(o) for _, o in counted]))


# ---------------------------------------------------------------- 2. goals and 3. teams
TABLES = 24
OBJECT_TYPES = ("Apple", "Tomato", "Potato", "Lettuce", "Egg", "Bread")


def goal_scene(clutter: int) -> Scene:
    """The kitchen with 2 x TABLES extra counters: an object on each of the first TABLES, then clutter."""
    base = load_scene("kitchen")
    extra: list[SceneObject] = []
    for k in range(TABLES):
        source = SceneObject(f"CounterTop|+05.00|+00.95|{k:+06.2f}", "CounterTop", (5.0, 0.95, float(k)))
        target = SceneObject(f"CounterTop|+08.00|+00.95|{k:+06.2f}", "CounterTop", (8.0, 0.95, float(k)))
        kind = OBJECT_TYPES[k % len(OBJECT_TYPES)]
        item = SceneObject(f"{kind}|+05.00|+01.00|{k:+06.2f}", kind, (5.0, 1.0, float(k)), parent=source.object_id,
                           mass=0.2)
        extra += [source, target, item]
    return add_clutter(replace(base, name="kitchen-tables", objects=(*base.objects, *extra)), clutter, seed=0)


def goal_proposal(g: int) -> Proposal:
    actions = []
    for k in range(g):
        kind = OBJECT_TYPES[k % len(OBJECT_TYPES)]
        actions.append(TerminalAction("PutObject", (f"{kind}|+05.00|+01.00|{k:+06.2f}",
                                                    f"CounterTop|+08.00|+00.95|{k:+06.2f}")))
    return Proposal((), tuple(actions))


def team_of(size: int) -> Team:
    """``size`` robots cycling through the default team's three kinds (skills and capacity)."""
    return tuple(Robot(f"robot{i + 1}", DEFAULT_TEAM[i % 3].skills, DEFAULT_TEAM[i % 3].mass_capacity)
                 for i in range(size))


def _pipeline(g: int, team_size: int, repeats: int, clutter: int) -> dict[str, object]:
    scene = goal_scene(clutter)
    request = PlanRequest(f"{g} put goals", scene=scene, robots=team_of(team_size))
    runs = []
    cpu = []
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        outcome, _ = plan_instruction(request, proposal=goal_proposal(g))
        runs.append((time.perf_counter() - start, outcome))
        cpu.append(time.process_time() - start_cpu)
    outcome = runs[-1][1]
    # A team of more than AI2-THOR's agents gets no plan.json (translate refuses it): the stages before it count.
    too_many = outcome.failure is not None and outcome.failure.stage is Stage.TRANSLATE and team_size > MAX_AGENTS
    if (outcome.failure is not None and not too_many) or outcome.allocation is None:
        raise SystemExit(f"g={g}, team {team_size}: {outcome.failure}")
    stage = {s: _median([o.seconds.get(s, 0.0) for _, o in runs]) for s in STAGES}
    a = outcome.allocation
    return {"total": _median([t for t, _ in runs]), "cpu": _median(cpu), "stages": stage, "makespan": a.makespan,
            "lower_bound": a.lower_bound, "gap": a.gap, "exact": a.exact,
            "valid": bool(outcome.validation and outcome.validation.valid),
            "kept": len(outcome.filtered.relevant_objects) if outcome.filtered else 0, "peak_mb": _peak_mb()}


def stage_table(title: str, label: str, values: Sequence[int], run: Callable[[int], dict[str, object]]) -> None:
    print(f"\n{title}")
    header = (f"{label:>5} {'kept':>5} " + " ".join(f"{s + ' ms':>12}" for s in STAGES)
              + f" {'total ms':>9} {'CPU ms':>8} {'makespan':>8} {'bound':>6} {'gap':>6} {'exact':>5} {'MB':>5}  valid")
    print(header)
    print("-" * len(header))
    totals = []
    for value in values:
        r = run(value)
        stages: dict[str, float] = r["stages"]  # type: ignore[assignment]
        totals.append(float(r["cpu"]))  # type: ignore[arg-type]
        print(f"{value:>5} {r['kept']:>5} " + " ".join(f"{stages[s] * 1e3:>12.1f}" for s in STAGES)
              + f" {float(r['total']) * 1e3:>9.1f} {float(r['cpu']) * 1e3:>8.1f} "  # type: ignore[arg-type]
              f"{r['makespan']:>8} {r['lower_bound']:>6} "
              f"{float(r['gap']):>6.1%} {'yes' if r['exact'] else 'no':>5} {float(r['peak_mb']):>5.0f}  "  # type: ignore[arg-type]
              f"{'yes' if r['valid'] else 'NO'}")
        sys.stdout.flush()
    print(_exponent(f"total CPU time in {label}", [float(v) for v in values], totals))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tables", default="clutter,goals,teams")
    parser.add_argument("--sizes", type=int, nargs="+", default=[0, 100, 1000, 10000, 20000])
    parser.add_argument("--goals", type=int, nargs="+", default=[1, 2, 4, 8, 16, 24])
    parser.add_argument("--teams", type=int, nargs="+", default=[3, 10, 30, 100])
    parser.add_argument("--goal-clutter", type=int, default=1000, help="clutter objects in the goals/teams scene")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--fd-timeout", type=float, default=300.0, help="seconds per Fast Downward run")
    parser.add_argument("--fd-max-n", type=int, default=1000, help="Fast Downward on the full problem up to this N")
    parser.add_argument("--child", nargs=2, metavar=("KIND", "VALUE"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        kind, value = args.child[0], int(args.child[1])
        if kind == "clutter":
            result = _ours_on_clutter(value, args.repeats)
        elif kind == "goals":
            result = _pipeline(value, 3, args.repeats, args.goal_clutter)
        else:
            result = _pipeline(4, value, args.repeats, args.goal_clutter)
        print(json.dumps(result))
        return 0
    tables = set(args.tables.split(","))
    print(f"{args.repeats} repeats (medians); Fast Downward lama-first, one run, timeout {args.fd_timeout:g} s")
    if "clutter" in tables:
        clutter_table(args.sizes, args.repeats, args.fd_timeout, args.fd_max_n)
    if "goals" in tables:
        stage_table(f"2. Goals: g independent put goals, kitchen + {2 * TABLES} counters + {args.goal_clutter} "
                    "clutter objects, default team of 3 (compute time; propose given)", "g", args.goals,
                    lambda g: _in_child("goals", g, args.repeats, args.goal_clutter))
    if "teams" in tables:
        stage_table("3. Teams: 4 put goals on the same scene, team of T robots of 3 kinds", "T", args.teams,
                    lambda t: _in_child("teams", t, args.repeats, args.goal_clutter))
    return 0


if __name__ == "__main__":
    sys.exit(main())
