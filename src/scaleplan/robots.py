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
import math
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import yaml

from scaleplan.errors import RobotError
from scaleplan.files import MB, exists, read_text
from scaleplan.printable import printable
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
MAX_NAME_CHARS = 64
MAX_TEAM = 200
"""Largest team: planning cost grows with the square of the team (pairs of robots lift together)."""
MAX_ROBOTS_FILE_BYTES = 1 * MB
MAX_YAML_NODES = 100_000


@dataclass(frozen=True)
class Robot:
    """A robot: a name, the skills it may execute, the mass it may lift alone (None: any)."""

    name: str
    skills: frozenset[str]
    mass_capacity: float | None = None

    def __post_init__(self) -> None:
        if not self.name or not self.name.strip():
            raise RobotError("a robot needs a name")
        if len(self.name) > MAX_NAME_CHARS or not self.name.isprintable():
            raise RobotError(f"robot name {printable(self.name, 80)!r}: a name is at most {MAX_NAME_CHARS} "
                             "printable characters")
        unknown = sorted(set(self.skills) - set(SKILLS))
        if unknown:
            raise RobotError(f"robot {self.name}: unknown skills {', '.join(unknown)}; known: {', '.join(SKILLS)}")
        if self.mass_capacity is not None and not (math.isfinite(self.mass_capacity) and self.mass_capacity > 0):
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
    if len(team) > MAX_TEAM:
        raise RobotError(f"a team of {len(team)} robots is more than the {MAX_TEAM} scaleplan plans for; "
                         "split the team or the task")
    names = [r.name for r in team]
    if len(set(names)) != len(names):
        repeated = sorted({n for n in names if names.count(n) > 1})
        raise RobotError(f"robot names must be unique; repeated: {', '.join(repeated)}")
    return team


def _robot_from_record(record: object, where: str) -> Robot:
    if not isinstance(record, dict):
        raise RobotError(f"{where}: each robot must be a mapping with name and skills")
    name = record.get("name") or record.get("dataset_name")
    skills = record.get("skills")
    if not isinstance(name, str) or not isinstance(skills, list):
        raise RobotError(f"{where}: each robot needs a 'name' (text) and 'skills' (a list)")
    if not all(isinstance(s, str) for s in skills):
        raise RobotError(f"{where}: robot {printable(name, 80)}: 'skills' must be a list of skill names")
    capacity = record.get("mass_capacity", record.get("mass"))
    if capacity is not None and (isinstance(capacity, bool) or not isinstance(capacity, int | float)
                                 or not math.isfinite(capacity)):
        raise RobotError(f"{where}: robot {printable(name, 80)}: mass_capacity must be a finite number of kg, "
                         f"got {printable(capacity, 40)}")
    limit = None if capacity is None or float(capacity) >= UNLIMITED_MASS else float(capacity)
    return Robot(name, frozenset(str(s) for s in skills), limit)


def smart_llm_team(ids: Iterable[int]) -> Team:
    """Robots by SMART-LLM's 1-based ids, renamed robot1..robotN by position (as SMART-LLM does)."""
    path = data_file("robots.json")
    try:
        records = json.loads(read_text(path, limit=MAX_ROBOTS_FILE_BYTES))["robots"]
    except (OSError, UnicodeDecodeError, ValueError, RecursionError, KeyError, TypeError) as exc:
        raise RobotError(f"{path}: cannot read the SMART-LLM robots ({printable(exc, 200)}); "
                         "check the data directory") from None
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
        document = _safe_yaml(read_text(path, limit=MAX_ROBOTS_FILE_BYTES))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        detail = " ".join(str(exc).split())  # YAML errors span several lines; the CLI prints one
        raise RobotError(f"{path}: cannot read robots file ({detail}); expected YAML or JSON with a 'robots' list"
                         ) from None
    except RecursionError:
        raise RobotError(f"{path}: nested too deeply to be a robots file") from None
    robots = document.get("robots") if isinstance(document, dict) else None
    if not isinstance(robots, list):
        raise RobotError(f"{path}: expected a top-level 'robots' list")
    return make_team(_robot_from_record(r, f"{path}: robot {i + 1}") for i, r in enumerate(robots))


class _NoAliasLoader(yaml.SafeLoader):
    """PyYAML's safe loader without aliases (``*a``): a robots file never needs them, and nested aliases
    expand exponentially (a "billion laughs" file of 300 bytes becomes gigabytes)."""

    def compose_node(self, parent: yaml.Node | None, index: object) -> yaml.Node | None:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.YAMLError(f"aliases (*{event.anchor}) are not allowed in a robots file {event.start_mark}")
        self._nodes = getattr(self, "_nodes", 0) + 1
        if self._nodes > MAX_YAML_NODES:
            raise yaml.YAMLError(f"more than {MAX_YAML_NODES} YAML nodes: too big to be a robots file")
        return super().compose_node(parent, index)  # type: ignore[arg-type]


def _safe_yaml(text: str) -> object:
    loader = _NoAliasLoader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def parse_team(spec: str | None) -> Team:
    """``None`` -> the default team; ``"1,2,3"`` -> SMART-LLM ids; otherwise a file path."""
    if spec is None or spec == "default":
        return DEFAULT_TEAM
    parts = [part.strip() for part in spec.split(",")]
    if all(part.isascii() and part.isdigit() for part in parts):  # "²".isdigit() is True, and int("²") fails
        if any(len(part) > 6 for part in parts):
            raise RobotError(f"--robots {printable(spec, 60)!r}: SMART-LLM robot ids are small whole numbers")
        return smart_llm_team(int(part) for part in parts)
    path = Path(spec)
    if not exists(path) or path.is_dir():
        raise RobotError(f"--robots {printable(spec, 200)!r} is neither SMART-LLM ids like 1,2,3 nor an existing file")
    return load_team_file(path)


load_team = parse_team
"""The Python API's name for :func:`parse_team` (``scaleplan.load_team("1,2")``, a robots file, or None)."""
