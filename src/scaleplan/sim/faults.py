"""Fault injection over ThorSim: make execution go wrong on purpose, to measure recovery instead of assuming it.

A :class:`FaultySim` wraps a :class:`~scaleplan.sim.thorsim.ThorSim` and counts the primitives sent to it
(``step`` and ``navigate_to`` calls after ``reset``; the first is number 0). Each :class:`Fault` fires at
one count:

================ =========================================================================================
kind             what happens at primitive ``at``
================ =========================================================================================
``fail-action``  that primitive is refused ("injected fault: ...") and changes nothing; later ones run
``move-object``  before it runs, ``object_id`` is moved into ``to`` (someone tidied it away)
``stop-robot``   from it on, every action of agent ``agent`` is refused ("robot stopped responding")
================ =========================================================================================

>>> from scaleplan.sim.thorsim import ThorSim
>>> sim = FaultySim(ThorSim(), (Fault("fail-action", at=0),))
>>> _ = sim.reset("kitchen")
>>> sim.step(action="ToggleObjectOff", objectId="LightSwitch|+00.00|+01.30|-02.90").metadata["errorMessage"]
'injected fault: ToggleObjectOff was refused'
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from scaleplan.errors import SimulatorError
from scaleplan.sim.thorsim import ThorSim
from scaleplan.sim.thorsim.events import ThorEvent
from scaleplan.world.scene import Scene

FAULT_KINDS = ("fail-action", "move-object", "stop-robot")
STOPPED = "robot stopped responding"


@dataclass(frozen=True)
class Fault:
    """One injected fault (see the module docstring)."""

    kind: str
    at: int
    agent: int = 0
    object_id: str = ""
    to: str = ""

    def __post_init__(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise SimulatorError(f"unknown fault {self.kind!r}; choose one of {', '.join(FAULT_KINDS)}")
        if self.at < 0:
            raise SimulatorError(f"a fault fires at primitive 0 or later, not {self.at}")
        if self.kind == "move-object" and not (self.object_id and self.to):
            raise SimulatorError("a move-object fault needs object_id and to (a receptacle id)")


class FaultySim:
    """A Simulator that is ThorSim plus faults; ``fired`` lists the faults that took effect this episode."""

    def __init__(self, inner: ThorSim, faults: tuple[Fault, ...]) -> None:
        self.inner = inner
        self.faults = faults
        self.count = 0
        self.stopped: set[int] = set()
        self.fired: list[Fault] = []

    @property
    def agent_count(self) -> int:
        return self.inner.agent_count

    def reset(self, scene: Scene | str) -> ThorEvent:
        self.count, self.stopped, self.fired = 0, set(), []
        return self.inner.reset(scene)

    def _before(self, action: str, agent_id: int) -> str:
        """Fire the faults due now; the refusal message for this primitive, or ''."""
        refusal = ""
        for fault in self.faults:
            if fault.at != self.count:
                continue
            if fault.kind == "move-object" and self.inner.displace(fault.object_id, fault.to):
                self.fired.append(fault)
            elif fault.kind == "stop-robot":
                self.stopped.add(fault.agent)
                self.fired.append(fault)
            elif fault.kind == "fail-action":
                refusal = f"injected fault: {action} was refused"
                self.fired.append(fault)
        self.count += 1
        if agent_id in self.stopped:
            return STOPPED
        return refusal

    def step(self, action: str | None = None, **kwargs: Any) -> ThorEvent:
        name = action if action is not None else str(kwargs.get("action", ""))
        agent_id = int(kwargs.get("agentId", 0) or 0)
        refusal = self._before(name, agent_id)
        if refusal:
            return self.inner.refuse(name, agent_id, refusal)
        return self.inner.step(action, **kwargs)

    def navigate_to(self, object_id: str, agent_id: int = 0) -> ThorEvent:
        refusal = self._before("navigate_to", agent_id)
        if refusal:
            return self.inner.refuse("NavigateTo", agent_id, refusal)
        return self.inner.navigate_to(object_id, agent_id)

    def cleaned_objects(self) -> frozenset[str]:
        return self.inner.cleaned_objects()

    @property
    def last_event(self) -> ThorEvent:
        return self.inner.last_event

    def close(self) -> None:
        self.inner.close()
