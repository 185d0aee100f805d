"""Agent actions without an object: moves, turns, teleports, Pass/Done, and the two pose queries.

There are no walls: moves always succeed (AI2-THOR checks collisions; see docs/thorsim.md).
With no navmesh, ``GetReachablePositions`` returns an empty list and ``GetInteractablePoses``
the one pose :meth:`ThorSim.navigate_to` would move to (so a script that navigates the
AI2-THOR way -- poses, then ``TeleportFull`` -- ends where the executor's navigation does).
"""

from __future__ import annotations

from collections.abc import Mapping

from scaleplan.sim.thorsim import messages
from scaleplan.sim.thorsim.containment import carrier
from scaleplan.sim.thorsim.context import ActionFailed, Context, Handler
from scaleplan.sim.thorsim.navigation import GRID_SIZE, carry, interaction_pose, move_agent, step_vector, where


def _move(ctx: Context) -> object:
    magnitude = ctx.number("moveMagnitude", GRID_SIZE)
    move_agent(ctx.world, ctx.agent, step_vector(ctx.agent, ctx.action, magnitude))
    return None


def _rotate(ctx: Context) -> object:
    degrees = ctx.number("degrees", 90.0)
    sign = -1.0 if ctx.action == "RotateLeft" else 1.0
    ctx.agent.rotation_y = round((ctx.agent.rotation_y + sign * degrees) % 360.0, 4)
    carry(ctx.world, ctx.agent)
    return None


def _look(ctx: Context) -> object:
    degrees = ctx.number("degrees", 30.0)
    sign = -1.0 if ctx.action == "LookUp" else 1.0
    ctx.agent.horizon = max(-30.0, min(60.0, ctx.agent.horizon + sign * degrees))
    return None


def _posture(ctx: Context) -> object:
    ctx.agent.standing = ctx.action == "Stand"
    return None


def _coordinate(ctx: Context, key: str, fallback: float) -> float:
    position = ctx.args.get("position")
    value = position[key] if isinstance(position, Mapping) and key in position else ctx.args.get(key, fallback)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ActionFailed(f"{key} must be a number, not {value!r}")
    return float(value)


def _teleport(ctx: Context) -> object:
    x, y, z = ctx.agent.position
    to = (_coordinate(ctx, "x", x), _coordinate(ctx, "y", y), _coordinate(ctx, "z", z))
    rotation = ctx.args.get("rotation")
    yaw: float | None = None
    if isinstance(rotation, Mapping):
        yaw = float(rotation.get("y", ctx.agent.rotation_y))
    elif isinstance(rotation, int | float) and not isinstance(rotation, bool):
        yaw = float(rotation)
    elif rotation is not None:
        raise ActionFailed(f"rotation must be a number or a dict with 'y', not {rotation!r}")
    if "horizon" in ctx.args:
        ctx.agent.horizon = ctx.number("horizon", ctx.agent.horizon)
    standing = ctx.args.get("standing")
    if isinstance(standing, bool):
        ctx.agent.standing = standing
    move_agent(ctx.world, ctx.agent, to, yaw)
    return None


def _noop(ctx: Context) -> object:
    return None


def _reachable_positions(ctx: Context) -> object:
    return []


def _interactable_poses(ctx: Context) -> object:
    oid = ctx.args.get("objectId")
    t = ctx.world.things.get(oid) if isinstance(oid, str) else None
    if t is None or t.hidden:
        raise ActionFailed(messages.INVALID_ID)
    agent = ctx.agent
    if carrier(ctx.world, t) == ctx.agent_id:
        (x, y, z), yaw = agent.position, agent.rotation_y
    else:
        (x, y, z), yaw = interaction_pose(agent, where(ctx.world, t))
    return [{"x": x, "y": y, "z": z, "rotation": yaw, "horizon": agent.horizon, "standing": agent.standing}]


HANDLERS: dict[str, Handler] = {
    "MoveAhead": _move,
    "MoveBack": _move,
    "MoveLeft": _move,
    "MoveRight": _move,
    "RotateLeft": _rotate,
    "RotateRight": _rotate,
    "LookUp": _look,
    "LookDown": _look,
    "Stand": _posture,
    "Crouch": _posture,
    "Teleport": _teleport,
    "TeleportFull": _teleport,
    "GetReachablePositions": _reachable_positions,
    "GetInteractablePoses": _interactable_poses,
    "Pass": _noop,
    "Done": _noop,
}
