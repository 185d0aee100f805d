"""Plan quality beyond "the goals were met" (issue 11), over MAT2-THOR-R and built-in demo instructions.

    SCALEPLAN_DATA=/work/shared/data .venv/bin/python benchmarks/plan_quality.py [--no-faults] [--limit N] [--no-tidy]

Every instruction is planned in ``verified`` mode and executed in ThorSim with execution repair off, so the
plan is measured as written. Rows:

- PDDL-valid plans that fail in ThorSim: the validator accepted the plan, and a step failed when executed;
- plan.py replays: the generated script, run against a ThorSim-backed ``ai2thor`` Controller
  (:mod:`scaleplan.sim.thorsim.controller`), succeeds and fails at exactly the steps ``--execute`` did;
- plan.py for built-in scenes that says it cannot run on real AI2-THOR;
- plans that leave something on or open that was off or closed at the start and neither the task's goals nor
  the instruction's reading asks for;
- plans acting inside a closed receptacle (a primitive on an object enclosed in a closed Fridge, Drawer, ..., or a
  PutObject onto one);
- plans that put an instrument (Knife, ButterKnife) on the floor (DropHandObject), or end with one in a hand;
- robots used, plans using more than one robot among those with several subtasks, mean makespan, idle
  robot-steps (team size x makespan - steps), and makespan / bound, the bound being the longest subtask on its
  fastest robot or coalition (``PlanOutcome.subtask_options``; see :func:`lower_bound`), and the same bound raised
  to the work a robot must do alone (:func:`workload_bound`);
- injected faults (an action refused half way; the robot acting half way stops) recovered: goals met with
  execution repair (verified mode, 2 rounds) against without.

It also runs on an older checkout (``PYTHONPATH=OLD/src``): rows that need code the checkout lacks print n/a.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Iterable, Mapping
from typing import Any

from scaleplan import settings
from scaleplan.pipeline.outcome import Mode
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.robots import DEFAULT_TEAM, Team
from scaleplan.sim.thorsim import ThorSim
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene

DEMO = [
    ("kitchen", "Put the apple in the fridge and switch off the light"),
    ("kitchen", "Slice the tomato, then put the slices on a plate"),
    ("kitchen", "Wash the mug and make coffee"),
    ("kitchen", "Toast a slice of bread"),
    ("kitchen", "Microwave the potato"),
    ("kitchen", "Boil an egg"),
    ("kitchen", "Warm the bread on the stove"),
    ("kitchen", "Put the fork, the spoon and the knife in the drawer"),
    ("living_room", "Put the book and the cellphone in the box"),
    ("bedroom", "Put the pencil and the pen in the drawer"),
    ("bathroom", "Put the plunger in the cabinet and turn off the light"),
    ("bathroom", "Put the soap bar in the sink and hang the towel"),
    ("FloorPlan14", "Fry an egg in the pan"),
]
SLICERS = ("Knife", "ButterKnife")
# PutObject's objectId is the receptacle it puts into: a Plate inside a closed Cabinet counts
ACTS_ON = frozenset({"PickupObject", "PutObject", "SliceObject", "CleanObject", "ToggleObjectOn", "ToggleObjectOff",
                     "BreakObject", "OpenObject", "CloseObject", "PushObject", "PullObject", "FillObjectWithLiquid"})


@dataclasses.dataclass
class Case:
    name: str
    scene: Scene
    instruction: str
    team: Team
    goals: tuple[Any, ...] = ()


def cases(limit: int | None) -> Iterable[Case]:
    data = settings.data_dir()
    for scene_name, instruction in DEMO:
        if scene_name.startswith("FloorPlan") and data is None:
            continue
        yield Case(f"demo/{scene_name}", load_scene(scene_name), instruction, DEFAULT_TEAM)
    if data is None:
        return
    from scaleplan.bench.datasets import load_tasks
    from scaleplan.bench.runner import task_team

    tasks = load_tasks(data / "benchmarks" / "mat2-thor-r.jsonl").tasks
    for task in tasks[:limit]:
        yield Case(task.id, load_scene(task.floor_plan), task.instruction, task_team(task), task.goals)


def request(case: Case, **extra: Any) -> PlanRequest:
    fields = {f.name for f in dataclasses.fields(PlanRequest)}
    options = {k: v for k, v in extra.items() if k in fields}
    return PlanRequest(case.instruction, scene=case.scene, robots=case.team, execute=True, goals=case.goals,
                       mode=Mode.VERIFIED, **options)


class Watch:
    """ThorSim, noting primitives on objects enclosed in a closed receptacle."""

    def __init__(self, agents: int) -> None:
        from scaleplan.sim.thorsim.containment import enclosed

        self.inner = ThorSim(agent_count=agents)
        self.enclosed = enclosed
        self.inside_closed: list[str] = []

    def step(self, action: str | None = None, **kwargs: Any) -> Any:
        world = self.inner.world
        thing = world.things.get(str(kwargs.get("objectId", "")))
        if action in ACTS_ON and thing is not None and self.enclosed(world, thing):
            self.inside_closed.append(f"{action}({thing.object_id})")
        return self.inner.step(action, **kwargs)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)


def left_on_or_open(scene: Scene, final: Iterable[Mapping[str, Any]], goals: Iterable[Any]) -> list[str]:
    wanted = {(str(getattr(g, "name", "")).lower(), str(getattr(getattr(g, "state", None), "value", "")))
              for g in goals}
    start = {o.object_id: o for o in scene.objects}
    found = []
    for o in final:
        before = start.get(str(o.get("objectId")))
        if before is None:
            continue
        kind = before.object_type.lower()
        if o.get("isToggled") and not before.is_toggled and (kind, "ON") not in wanted:
            found.append(f"{before.object_type} left on")
        if o.get("isOpen") and not before.is_open and (kind, "OPENED") not in wanted:
            found.append(f"{before.object_type} left open")
    return found


def lower_bound(outcome: Any) -> int | None:
    """The issue's bound: the longest subtask on its fastest robot or coalition. Each option's duration is the
    subtask planned alone from the initial state, so a dependent subtask includes what it depends on (chaining
    them would count that twice); parallel robots can still beat it, so it is a yardstick, not a proof."""
    options = getattr(outcome, "subtask_options", None)
    if not options:
        return None
    return max((min(o.duration for o in opts) for opts in options.values() if opts), default=None)


def workload_bound(outcome: Any) -> int | None:
    """:func:`lower_bound`, or more when one robot is in every option of several subtasks (the only robot with a
    skill): it must do all of them one after the other. The same yardstick caveat applies."""
    options = getattr(outcome, "subtask_options", None)
    bound = lower_bound(outcome)
    if not options or bound is None:
        return bound
    robots = {r for opts in options.values() for o in opts for r in o.robots}
    forced = [sum(min(o.duration for o in opts) for opts in options.values()
                  if opts and all(r in o.robots for o in opts)) for r in sorted(robots)]
    return max([bound, *forced])


def replays(artefacts: Mapping[str, str], case: Case, records: Any) -> bool | None:
    try:
        from scaleplan.sim.thorsim.controller import replay_plan_script
    except ImportError:
        return None
    steps = replay_plan_script(artefacts["plan.py"], {case.scene.name: case.scene})
    return [s["success"] for s in steps] == [r.success for r in records]


def faults_recovered(case: Case, outcome: Any) -> tuple[int, int, int] | None:
    """(faults that took effect, goals met without repair, with repair)."""
    try:
        from scaleplan.sim.faults import Fault, FaultySim
    except ImportError:
        return None
    calls = [(i, robot) for i, robot in enumerate(
        r.step.robot for r in outcome.execution.records for _ in r.primitives)]
    if not calls:
        return (0, 0, 0)
    middle, robot = calls[len(calls) // 2]
    agent = [r.name for r in case.team].index(robot)
    took = without = with_repair = 0
    for fault in (Fault("fail-action", at=middle), Fault("stop-robot", at=middle, agent=agent)):
        for rounds in (0, 2):
            sim = FaultySim(ThorSim(agent_count=len(case.team)), (fault,))
            result, _ = plan_instruction(request(case, max_execution_repairs=rounds), simulator=sim)
            complete = result.score is not None and result.score.complete
            if rounds == 0:
                took += bool(sim.fired)
                without += complete
            else:
                with_repair += complete
    return took, without, with_repair


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-faults", action="store_true", help="skip the fault-injection rows")
    parser.add_argument("--limit", type=int, help="at most N MAT2-THOR-R tasks")
    parser.add_argument("--no-tidy", action="store_true", help="plan without the tidy-up stage")
    parser.add_argument("--per-plan", action="store_true", help="also print each plan's makespan and bounds")
    options = parser.parse_args()
    extra = {"tidy": False} if options.no_tidy else {}
    n = {k: 0 for k in ("cases", "plans", "valid_fail", "replay_ok", "replay_n", "builtin_refuse", "builtin",
                        "left", "inside", "floor", "knife_held", "multi", "multi_n", "faults", "without", "with")}
    robots_used: list[int] = []
    makespans: list[int] = []
    idle: list[int] = []
    ratios: list[float] = []
    workload_ratios: list[float] = []
    mat2_ratios: list[float] = []
    mat2_workload_ratios: list[float] = []
    per_plan: list[str] = []
    fault_rows = None if options.no_faults else 0
    for case in cases(options.limit):
        n["cases"] += 1
        watch = Watch(len(case.team))
        outcome, artefacts = plan_instruction(request(case, max_execution_repairs=0, **extra), simulator=watch)  # type: ignore[arg-type]
        if outcome.schedule is None or outcome.execution is None:
            continue
        n["plans"] += 1
        steps = outcome.schedule.steps
        valid = outcome.validation is not None and outcome.validation.valid
        n["valid_fail"] += valid and bool(outcome.execution.failures)
        ok = replays(artefacts, case, outcome.execution.records)
        if ok is not None:
            n["replay_n"] += 1
            n["replay_ok"] += ok
        if not case.scene.name.startswith("FloorPlan"):
            n["builtin"] += 1
            n["builtin_refuse"] += "cannot run on real AI2-THOR" in artefacts.get("plan.py", "")
        # wanted on or open: what the task's goals or the instruction's reading ask for
        n["left"] += bool(left_on_or_open(case.scene, outcome.execution.final_objects, (*case.goals, *(
            outcome.proposal.goals if outcome.proposal is not None else ()))))
        n["inside"] += bool(watch.inside_closed)
        n["floor"] += any(s.skill == "DropHandObject" and s.args and s.args[0].split("|")[0] in SLICERS
                          for s in steps)
        n["knife_held"] += any(o.get("isPickedUp") and str(o.get("objectType")) in SLICERS
                               for o in outcome.execution.final_objects)
        used = len({s.robot for s in steps})
        robots_used.append(used)
        makespans.append(outcome.schedule.makespan)
        idle.append(len(case.team) * outcome.schedule.makespan - len(steps))
        mat2 = case.name.startswith("mat2r")
        bound, workload = lower_bound(outcome), workload_bound(outcome)
        if bound:
            ratios.append(outcome.schedule.makespan / bound)
            if mat2:
                mat2_ratios.append(outcome.schedule.makespan / bound)
        if workload:
            workload_ratios.append(outcome.schedule.makespan / workload)
            if mat2:
                mat2_workload_ratios.append(outcome.schedule.makespan / workload)
        per_plan.append(f"{case.name}: makespan {outcome.schedule.makespan}, bound {bound}, one-robot bound "
                        f"{workload}, robots {used}/{len(case.team)}, subtasks {len(outcome.subtasks)}"
                        + (f", inside a closed receptacle: {', '.join(watch.inside_closed)}" if watch.inside_closed
                           else ""))
        if len(outcome.subtasks) > 1:
            n["multi_n"] += 1
            n["multi"] += used > 1
        if fault_rows is not None:
            counted = faults_recovered(case, outcome)
            if counted is None:
                fault_rows = None
            else:
                for key, value in zip(("faults", "without", "with"), counted, strict=True):
                    n[key] += value

    def mean(values: list[int] | list[float], digits: int = 2) -> str:
        return f"{sum(values) / len(values):.{digits}f}" if values else "n/a"

    rows = [
        ("instructions (demo + MAT2-THOR-R)", str(n["cases"])),
        ("plans executed", str(n["plans"])),
        ("PDDL-valid plans that fail in ThorSim", str(n["valid_fail"])),
        ("plan.py replays --execute exactly", f"{n['replay_ok']}/{n['replay_n']}" if n["replay_n"] else "n/a"),
        ("plan.py for built-in scenes says it cannot run on AI2-THOR", f"{n['builtin_refuse']}/{n['builtin']}"),
        ("plans leaving something on or open", str(n["left"])),
        ("plans acting inside a closed receptacle", str(n["inside"])),
        ("plans putting a knife on the floor", str(n["floor"])),
        ("plans ending with a knife in a robot's hand", str(n["knife_held"])),
        ("robots used per plan (mean)", mean(robots_used)),
        ("plans with several subtasks using >1 robot", f"{n['multi']}/{n['multi_n']}"),
        ("makespan (mean)", mean(makespans)),
        ("idle robot-steps per plan (mean)", mean(idle)),
        ("makespan / bound (mean)", mean(ratios)),
        ("makespan / bound (max)", f"{max(ratios):.2f}" if ratios else "n/a"),
        ("makespan / bound with one-robot workloads (mean)", mean(workload_ratios)),
        ("MAT2-THOR-R only: makespan / bound (mean)", mean(mat2_ratios, 3)),
        ("MAT2-THOR-R only: the same, the bound lowered to the makespan where it exceeds it",
         mean([max(r, 1.0) for r in mat2_ratios], 3)),
        ("MAT2-THOR-R only: makespan / bound with one-robot workloads (mean)", mean(mat2_workload_ratios, 3)),
        ("injected faults that took effect", "n/a" if fault_rows is None else str(n["faults"])),
        ("  goals met without execution repair", "n/a" if fault_rows is None else str(n["without"])),
        ("  goals met with execution repair", "n/a" if fault_rows is None else str(n["with"])),
    ]
    width = max(len(r[0]) for r in rows)
    print(f"| {'measure'.ljust(width)} | value |")
    print(f"|{'-' * (width + 2)}|-------|")
    for label, value in rows:
        print(f"| {label.ljust(width)} | {value} |")
    if options.per_plan:
        print("\n".join(per_plan))


if __name__ == "__main__":
    main()
