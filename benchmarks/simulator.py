"""ThorSim speed: primitive steps per second.

    SCALEPLAN_DATA=/path/to/data .venv/bin/python benchmarks/simulator.py [--steps N] [--scene FloorPlan1]

Rows: a real AI2-THOR scene (FloorPlan1 from the data directory, else the built-in
kitchen) with 4 agents, and the same scene with 5000 clutter objects. The action mix
is PickupObject / PutObject / OpenObject / CloseObject / ToggleObjectOn / ToggleObjectOff
with forceAction, round robin over the agents, plus one navigate_to in ten; about half
the actions fail (hand full, nothing held, already open, ...), as in real plans. Column
"steps/s" does not read event.metadata (it is built lazily); "with metadata" reads
``event.metadata["objects"]`` after every step.
"""

from __future__ import annotations

import argparse
import random
import time
from collections.abc import Callable

from scaleplan import settings
from scaleplan.errors import ScaleplanError
from scaleplan.sim.thorsim import ThorSim
from scaleplan.world.clutter import add_clutter
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene

AGENTS = 4


def workload(scene: Scene, steps: int, seed: int) -> list[tuple[str, str, int]]:
    rng = random.Random(seed)
    by_flag: dict[str, list[str]] = {}
    for o in scene.objects:
        for f in o.flags:
            by_flag.setdefault(f, []).append(o.object_id)
    every = [o.object_id for o in scene.objects]
    plan: list[tuple[str, str, int]] = []
    kinds = [
        ("PickupObject", "pickupable"), ("PutObject", "receptacle"), ("OpenObject", "openable"),
        ("CloseObject", "openable"), ("ToggleObjectOn", "toggleable"), ("ToggleObjectOff", "toggleable"),
    ]  # fmt: skip
    for i in range(steps):
        agent = i % AGENTS
        if i % 10 == 9:
            plan.append(("navigate", rng.choice(every), agent))
            continue
        action, flag = rng.choice(kinds)
        plan.append((action, rng.choice(by_flag.get(flag) or every), agent))
    return plan


def measure(scene: Scene, steps: int, read_metadata: bool) -> float:
    sim = ThorSim(agent_count=AGENTS, seed=0)
    sim.reset(scene)
    plan = workload(scene, steps, seed=1)
    step: Callable[..., object] = sim.step
    start = time.perf_counter()
    for action, target, agent in plan:
        if action == "navigate":
            event = sim.navigate_to(target, agent)
        else:
            event = step(action=action, objectId=target, agentId=agent, forceAction=True)
        if read_metadata:
            _ = event.metadata["objects"]  # type: ignore[attr-defined]
    return steps / (time.perf_counter() - start)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--scene", default="FloorPlan1")
    parser.add_argument("--clutter", type=int, default=5000)
    args = parser.parse_args()
    try:
        base = load_scene(args.scene)
    except ScaleplanError as exc:
        print(f"({args.scene} unavailable: {exc}; using the built-in kitchen)")
        base = load_scene("kitchen")
    rows = [(f"{base.name} ({len(base.objects)} objects)", base)]
    cluttered = add_clutter(base, args.clutter, seed=0)
    rows.append((f"{base.name} + {args.clutter} clutter ({len(cluttered.objects)} objects)", cluttered))
    print(f"data dir: {settings.data_dir()}   agents: {AGENTS}   steps per row: {args.steps}")
    print(f"{'scene':<48} {'steps/s':>10} {'with metadata':>14}")
    for label, scene in rows:
        fast = measure(scene, args.steps, read_metadata=False)
        slow_steps = max(200, args.steps // (20 if len(scene.objects) > 1000 else 4))
        full = measure(scene, slow_steps, read_metadata=True)
        print(f"{label:<48} {fast:>10,.0f} {full:>14,.0f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
