"""The real AI2-THOR simulator behind scaleplan's Simulator interface (extra ``scaleplan[thor]``).

``ThorBackend`` drives ``ai2thor.controller.Controller`` (``agentCount`` agents, the
``CloudRendering`` platform or an X display). The constructor does no I/O;
:meth:`ThorBackend.connect` (or ``with ThorBackend(...) as sim:``) starts Unity. When
it cannot -- ai2thor not installed, no build downloadable, no display, no GPU for
CloudRendering -- it raises one :class:`~scaleplan.errors.ThorUnavailableError` that
says what to try.

Navigation (:meth:`ThorBackend.navigate_to`) asks AI2-THOR for interactable poses of
the object (``GetInteractablePoses``, over the reachable positions within
``visibility_distance + 0.5`` m of it when there are any) and teleports the agent to the one nearest to the
agent (``TeleportFull``), trying the next on a collision; when there are none it teleports
to the reachable position (``GetReachablePositions``, read at reset) nearest to the
object, facing it. ``actionReturn`` is the straight-line distance moved.

CLEANED bookkeeping, the same as ThorSim's: after every action, every object inside a
SinkBasin (or BathtubBasin) whose water source -- the nearest Faucet (or ShowerHead) --
is running counts as washed; so does the target of a successful ``CleanObject``.

Only AI2-THOR's own scenes load (``FloorPlanN``); a Scene's edited states or clutter
are not applied to the real simulator.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
from collections.abc import Callable, Mapping
from types import TracebackType
from typing import Any

from scaleplan.errors import SimulatorError, ThorUnavailableError
from scaleplan.world.scene import Scene

ControllerFactory = Callable[..., Any]

PLATFORMS: tuple[str, ...] = ("auto", "cloud", "x11")
MAX_AGENTS = 6
WATER_SOURCES: Mapping[str, tuple[str, ...]] = {"SinkBasin": ("Faucet",), "BathtubBasin": ("Faucet", "ShowerHead")}
_SCENE_NAME = re.compile(r"^FloorPlan\d+(_physics)?$")
_TELEPORT_TRIES = 8

WHAT_TO_TRY = (
    "what to try: install the extra with pip install 'scaleplan[thor]'; on a headless machine with a GPU use "
    "--thor-platform cloud (AI2-THOR CloudRendering, needs Vulkan); with a screen set DISPLAY and use "
    "--thor-platform x11; or run the built-in emulator instead with --sim thorsim"
)


def _unavailable(reason: str) -> ThorUnavailableError:
    return ThorUnavailableError(f"real AI2-THOR cannot run here: {reason}; {WHAT_TO_TRY}")


def _default_factory() -> ControllerFactory:
    try:
        from ai2thor.controller import Controller
    except ImportError as exc:
        raise _unavailable(f"the ai2thor package is not installed ({exc})") from None
    return Controller


def _xyz(value: object) -> tuple[float, float, float] | None:
    if not isinstance(value, Mapping):
        return None
    try:
        return (float(value["x"]), float(value["y"]), float(value["z"]))
    except (KeyError, TypeError, ValueError):
        return None


def _agent_event(event: Any, agent_id: int) -> Any:
    events = getattr(event, "events", None) or [event]
    return events[agent_id] if 0 <= agent_id < len(events) else event


def _success(event: Any, agent_id: int) -> bool:
    return bool(_agent_event(event, agent_id).metadata.get("lastActionSuccess", False))


class _NoEvent:
    """What ``last_event`` is before the first reset."""

    def __init__(self) -> None:
        self.metadata: dict[str, Any] = {
            "objects": [],
            "lastActionSuccess": False,
            "errorMessage": "no scene is loaded: call reset(scene) first",
        }
        self.events: list[Any] = [self]


class ThorBackend:
    """AI2-THOR as a :class:`~scaleplan.sim.protocol.Simulator` (see the module docstring).

    ``controller_factory`` builds the controller from keyword arguments (default:
    ``ai2thor.controller.Controller``); tests inject a fake one.
    """

    def __init__(
        self,
        agent_count: int = 1,
        *,
        platform: str = "auto",
        controller_factory: ControllerFactory | None = None,
        grid_size: float = 0.25,
        visibility_distance: float = 1.5,
        width: int = 300,
        height: int = 300,
        controller_options: Mapping[str, Any] | None = None,
    ) -> None:
        if not 1 <= agent_count <= MAX_AGENTS:
            raise SimulatorError(f"AI2-THOR runs 1 to {MAX_AGENTS} agents, asked for {agent_count}")
        if platform not in PLATFORMS:
            raise SimulatorError(f"unknown AI2-THOR platform {platform!r}; choose one of {', '.join(PLATFORMS)}")
        self.agent_count = agent_count
        self.platform = platform
        self._factory = controller_factory
        self._options: dict[str, Any] = {
            "agentCount": agent_count,
            "gridSize": grid_size,
            "visibilityDistance": visibility_distance,
            "width": width,
            "height": height,
            **dict(controller_options or {}),
        }
        self._reach = visibility_distance + 0.5  # reachable spots this close to an object are asked about
        self._controller: Any = None
        self._last: Any = None
        self._reachable: list[tuple[float, float, float]] = []
        self._cleaned: set[str] = set()

    # -- lifecycle ---------------------------------------------------------------------
    def _platform_options(self) -> dict[str, Any]:
        choice = self.platform
        if choice == "auto":
            choice = "x11" if os.environ.get("DISPLAY") else "cloud"
        if choice == "x11":
            if not os.environ.get("DISPLAY"):
                raise _unavailable("--thor-platform x11 needs an X display, but DISPLAY is not set")
            return {}
        try:
            from ai2thor.platform import CloudRendering
        except ImportError as exc:
            raise _unavailable(f"no DISPLAY is set and CloudRendering is not available ({exc})") from None
        return {"platform": CloudRendering}

    def connect(self) -> ThorBackend:
        """Start the AI2-THOR controller (downloads the Unity build on first use)."""
        if self._controller is not None:
            return self
        factory = self._factory if self._factory is not None else _default_factory()
        options = {**self._options, **self._platform_options()}
        try:
            self._controller = factory(**options)
        except ThorUnavailableError:
            raise
        except Exception as exc:  # ai2thor raises many kinds: download, Unity start, X, Vulkan
            raise _unavailable(f"the controller failed to start ({type(exc).__name__}: {exc})") from exc
        return self

    def __enter__(self) -> ThorBackend:
        return self.connect()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def close(self) -> None:
        controller, self._controller = self._controller, None
        if controller is not None:
            with contextlib.suppress(Exception):  # a dying Unity process has nothing more to tell us
                controller.stop()

    @property
    def connected(self) -> bool:
        return self._controller is not None

    def _require(self) -> Any:
        if self._controller is None:
            raise SimulatorError("the AI2-THOR backend is not connected: call connect() or use it in a with block")
        return self._controller

    # -- Simulator protocol --------------------------------------------------------------
    def reset(self, scene: Scene) -> Any:
        controller = self._require()
        if not _SCENE_NAME.match(scene.name):
            raise SimulatorError(
                f"real AI2-THOR loads only its own scenes (FloorPlanN), not {scene.name!r}; "
                "use --sim thorsim for built-in or edited scenes"
            )
        try:
            controller.reset(scene=scene.name)
            positions = controller.step(action="GetReachablePositions").metadata.get("actionReturn") or []
        except Exception as exc:
            raise SimulatorError(f"AI2-THOR could not load {scene.name}: {type(exc).__name__}: {exc}") from exc
        self._reachable = [p for p in (_xyz(q) for q in positions) if p is not None]
        self._cleaned = set()
        self._last = controller.last_event
        self._track_cleaning(self._last, "", {})
        return self._last

    def step(self, action: str, **kwargs: Any) -> Any:
        controller = self._require()
        try:
            event = controller.step(action=action, **kwargs)
        except Exception as exc:
            raise SimulatorError(f"AI2-THOR failed on {action}: {type(exc).__name__}: {exc}") from exc
        self._last = event
        self._track_cleaning(event, action, kwargs)
        return event

    def navigate_to(self, object_id: str, agent_id: int = 0) -> Any:
        start = _xyz(_agent_event(self.last_event, agent_id).metadata.get("agent", {}).get("position"))
        target = next((o for o in self.last_event.metadata.get("objects", []) if o.get("objectId") == object_id), None)
        goal = _xyz(target.get("position")) if target is not None else None
        # Asking only about reachable spots within reach of the object keeps GetInteractablePoses fast.
        near = [p for p in self._reachable if goal is not None and math.dist(p, goal) <= self._reach]
        extra = {"positions": [{"x": p[0], "y": p[1], "z": p[2]} for p in near]} if near else {}
        event = self.step("GetInteractablePoses", objectId=object_id, agentId=agent_id, **extra)
        if not _success(event, agent_id) or target is None:
            return event
        poses = [p for p in (event.metadata.get("actionReturn") or []) if isinstance(p, Mapping)]
        poses.sort(key=lambda p: math.dist(start, _xyz(p) or start) if start else 0.0)
        for pose in poses[:_TELEPORT_TRIES]:
            event = self.step(
                "TeleportFull",
                position={"x": pose["x"], "y": pose["y"], "z": pose["z"]},
                rotation={"x": 0.0, "y": pose.get("rotation", 0.0), "z": 0.0},
                horizon=pose.get("horizon", 0.0),
                standing=pose.get("standing", True),
                agentId=agent_id,
            )
            if _success(event, agent_id):
                return self._travelled(event, agent_id, start)
        if goal is not None and self._reachable and not poses:
            spot = min(self._reachable, key=lambda p: (math.dist(p, goal), p))
            facing = math.degrees(math.atan2(goal[0] - spot[0], goal[2] - spot[2])) % 360.0
            event = self.step(
                "TeleportFull",
                position={"x": spot[0], "y": spot[1], "z": spot[2]},
                rotation={"x": 0.0, "y": facing, "z": 0.0},
                horizon=30.0,
                standing=True,
                agentId=agent_id,
            )
            if _success(event, agent_id):
                return self._travelled(event, agent_id, start)
        return event

    def cleaned_objects(self) -> frozenset[str]:
        return frozenset(self._cleaned)

    @property
    def last_event(self) -> Any:
        """The latest event; before any reset, an empty failed event saying so."""
        return self._last if self._last is not None else _NoEvent()

    # -- bookkeeping ---------------------------------------------------------------------
    @staticmethod
    def _travelled(event: Any, agent_id: int, start: tuple[float, float, float] | None) -> Any:
        end = _xyz(_agent_event(event, agent_id).metadata.get("agent", {}).get("position"))
        moved = math.dist(start, end) if start is not None and end is not None else 0.0
        _agent_event(event, agent_id).metadata["actionReturn"] = moved
        event.metadata["actionReturn"] = moved
        return event

    def _track_cleaning(self, event: Any, action: str, kwargs: Mapping[str, Any]) -> None:
        meta = event.metadata
        agent_id = int(kwargs.get("agentId", 0) or 0)
        if action == "CleanObject" and _success(event, agent_id) and isinstance(kwargs.get("objectId"), str):
            self._cleaned.add(kwargs["objectId"])
        objects = [o for o in meta.get("objects", []) if isinstance(o, Mapping) and "objectId" in o]
        by_id = {o["objectId"]: o for o in objects}
        for basin in objects:
            sources = WATER_SOURCES.get(str(basin.get("objectType")))
            where = _xyz(basin.get("position"))
            if sources is None or where is None:
                continue
            taps = [o for o in objects if o.get("objectType") in sources and _xyz(o.get("position")) is not None]
            if not taps:
                continue
            tap = min(taps, key=lambda o: (math.dist(where, _xyz(o.get("position")) or where), o["objectId"]))
            if tap.get("isToggled") is True:
                self._cleaned.update(_inside(basin["objectId"], by_id))


def _inside(root: str, by_id: Mapping[str, Mapping[str, Any]]) -> set[str]:
    found: set[str] = set()
    stack = list(by_id[root].get("receptacleObjectIds") or [])
    while stack:
        current = stack.pop()
        if current in found or current not in by_id:
            continue
        found.add(current)
        stack.extend(by_id[current].get("receptacleObjectIds") or [])
    return found
