"""Robots and teams: skills (A_i ⊆ A) and carrying capacity.

Teams come from SMART-LLM robot ids (``"1,2,3"``, read from the reference data's
``robots.json``), from a YAML/JSON file of robots, or from the built-in default
team below (written for this project, usable with no data directory).

A robots file::

    robots:
      - name: robot1
        skills: [GoToObject, PickupObject, PutObject]
        mass_capacity: 2.0        # kg; omit for no limit
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import yaml

from scaleplan.errors import RobotError
from scaleplan.settings import data_file

SKILLS: tuple[str, ...] = (
    "GoToObject",
    "PickupObject",
    "PutObject",
    "OpenObject",
    "CloseObject",
    "SwitchOn",
    "SwitchOff",
    "SliceObject",
    "CleanObject",
    "BreakObject",
    "ThrowObject",
    "DropHandObject",
    "PushObject",
    "PullObject",
)

# SMART-LLM's robots.py uses 100 kg for "no limit"; at or above it we store None.
UNLIMITED_MASS = 100.0


@dataclass(frozen=True)
class Robot:
    """A robot: a name, the skills it may execute, the mass it may lift alone (None: any)."""

    name: str
    skills: frozenset[str]
    mass_capacity: float | None = None

    def __post_init__(self) -> None:
        if not self.name:
            raise RobotError("a robot needs a name")
        unknown = sorted(set(self.skills) - set(SKILLS))
        if unknown:
            raise RobotError(f"robot {self.name}: unknown skills {', '.join(unknown)}; known: {', '.join(SKILLS)}")
        if self.mass_capacity is not None and self.mass_capacity <= 0:
            raise RobotError(f"robot {self.name}: mass_capacity must be positive, got {self.mass_capacity}")

    def can(self, skill: str) -> bool:
        return skill in self.skills

    def can_lift(self, mass: float) -> bool:
        return self.mass_capacity is None or mass <= self.mass_capacity


Team = tuple[Robot, ...]

DEFAULT_TEAM: Team = (
    Robot("robot1", frozenset(SKILLS)),
    Robot("robot2", frozenset(SKILLS), mass_capacity=2.0),
    Robot(
        "robot3",
        frozenset({"GoToObject", "PickupObject", "PutObject", "OpenObject", "CloseObject", "SwitchOn", "SwitchOff"}),
        mass_capacity=1.0,
    ),
)


def make_team(robots: Iterable[Robot]) -> Team:
    team = tuple(robots)
    if not team:
        raise RobotError("a team needs at least one robot")
    names = [r.name for r in team]
    if len(set(names)) != len(names):
        raise RobotError(f"robot names must be unique, got {names}")
    return team


def _robot_from_record(record: object, where: str) -> Robot:
    if not isinstance(record, dict):
        raise RobotError(f"{where}: each robot must be a mapping with name and skills")
    name = record.get("name") or record.get("dataset_name")
    skills = record.get("skills")
    if not isinstance(name, str) or not isinstance(skills, list):
        raise RobotError(f"{where}: each robot needs a 'name' (text) and 'skills' (a list)")
    capacity = record.get("mass_capacity", record.get("mass"))
    if capacity is not None and not isinstance(capacity, int | float):
        raise RobotError(f"{where}: robot {name}: mass_capacity must be a number")
    limit = None if capacity is None or float(capacity) >= UNLIMITED_MASS else float(capacity)
    return Robot(name, frozenset(str(s) for s in skills), limit)


def smart_llm_team(ids: Iterable[int]) -> Team:
    """Robots by SMART-LLM's 1-based ids, renamed robot1..robotN by position (as SMART-LLM does)."""
    path = data_file("robots.json")
    records = json.loads(path.read_text())["robots"]
    team = []
    for position, robot_id in enumerate(ids, start=1):
        if not 1 <= robot_id <= len(records):
            raise RobotError(f"SMART-LLM robot ids run from 1 to {len(records)}, got {robot_id}")
        base = _robot_from_record(records[robot_id - 1], f"{path}: robot {robot_id}")
        team.append(Robot(f"robot{position}", base.skills, base.mass_capacity))
    return make_team(team)


def load_team_file(path: Path) -> Team:
    """A team from a YAML or JSON file with a top-level ``robots`` list."""
    try:
        document = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        detail = " ".join(str(exc).split())  # YAML errors span several lines; the CLI prints one
        raise RobotError(f"{path}: cannot read robots file ({detail}); expected YAML or JSON with a 'robots' list"
                         ) from None
    robots = document.get("robots") if isinstance(document, dict) else None
    if not isinstance(robots, list):
        raise RobotError(f"{path}: expected a top-level 'robots' list")
    return make_team(_robot_from_record(r, f"{path}: robot {i + 1}") for i, r in enumerate(robots))


def parse_team(spec: str | None) -> Team:
    """``None`` -> the default team; ``"1,2,3"`` -> SMART-LLM ids; otherwise a file path."""
    if spec is None or spec == "default":
        return DEFAULT_TEAM
    if all(part.strip().isdigit() for part in spec.split(",")):
        return smart_llm_team(int(part) for part in spec.split(","))
    path = Path(spec)
    if not path.is_file():
        raise RobotError(f"--robots {spec!r} is neither SMART-LLM ids like 1,2,3 nor an existing file")
    return load_team_file(path)


load_team = parse_team
"""The Python API's name for :func:`parse_team` (``scaleplan.load_team("1,2")``, a robots file, or None)."""
