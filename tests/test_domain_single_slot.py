"""Single-slot receptacles (burners, toaster, coffee machine, holders): the domain and ThorSim agree.

A StoveBurner with a Pot on it refuses a Pan in AI2-THOR ("No valid positions to place object found");
the PDDL problem marks it occupied at the start, so the planner picks a free burner (and the knob that
switches that burner) and a plan the validator accepts runs without a failure.
"""

from __future__ import annotations

import pytest

from scaleplan.domains import load_domain
from scaleplan.domains.household import (
    GroundAction,
    HouseholdProblem,
    describe,
    ground_terminal_action,
    problem_from_scene,
)
from scaleplan.pddl.model import Atom
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.robots import DEFAULT_TEAM
from scaleplan.sim.thorsim import ThorSim
from scaleplan.task import TerminalAction
from scaleplan.validator import validate_plan
from scaleplan.world.knowledge import SINGLE_SLOT
from scaleplan.world.scene import Scene, SceneObject

R = frozenset({"receptacle"})
P = frozenset({"pickupable"})


def stove() -> Scene:
    """Two burners, the first taken by a Pot; a Pan and a Toaster with a slice of bread in it."""
    return Scene("stove", "kitchen", (
        SceneObject("CounterTop|1", "CounterTop", (0, 0.9, 0), flags=R),
        SceneObject("StoveBurner|1", "StoveBurner", (1, 0.9, 0), flags=R),
        SceneObject("StoveBurner|2", "StoveBurner", (1.5, 0.9, 0), flags=R),
        SceneObject("StoveKnob|1", "StoveKnob", (1, 1, 0.3), flags=frozenset({"toggleable"}),
                    controlled_objects=("StoveBurner|1",)),
        SceneObject("StoveKnob|2", "StoveKnob", (1.5, 1, 0.3), flags=frozenset({"toggleable"}),
                    controlled_objects=("StoveBurner|2",)),
        SceneObject("Pot|1", "Pot", (1, 0.95, 0), parent="StoveBurner|1", mass=0.5, flags=P | R),
        SceneObject("Pan|1", "Pan", (0.2, 0.95, 0), parent="CounterTop|1", mass=0.5, flags=P | R),
        SceneObject("Toaster|1", "Toaster", (-1, 0.9, 0), parent="CounterTop|1", flags=R | {"toggleable"}),
    ))


def _mass(hp: HouseholdProblem, item: str) -> str:
    return next(a.args[1] for a in hp.problem.init if a.predicate == "mass-class" and a.args[0] == item)


def test_the_simulator_and_the_domain_share_one_table() -> None:
    from scaleplan.sim.thorsim import rules

    assert rules.SINGLE_SLOT is SINGLE_SLOT
    assert {"StoveBurner", "Toaster", "CoffeeMachine", "TowelHolder"} <= SINGLE_SLOT


def test_initial_occupants_mark_their_slot_and_a_second_object_is_refused() -> None:
    hp = problem_from_scene(stove(), DEFAULT_TEAM)
    assert Atom("occupied", ("stoveburner_1",)) in hp.problem.init
    assert Atom("occupied", ("stoveburner_2",)) not in hp.problem.init
    assert Atom("single-slot", ("toaster_1",)) in hp.problem.init
    plan = [GroundAction("gotoobject", ("robot1", "pan_1")),
            GroundAction("pickupobject", ("robot1", "pan_1", "countertop_1", _mass(hp, "pan_1"))),
            GroundAction("gotoobject", ("robot1", "stoveburner_1"))]
    domain = load_domain("household")
    for name in ("putobject", "putobject-slot"):
        put = GroundAction(name, ("robot1", "pan_1", "stoveburner_1", "kind-pan", "kind-stoveburner"))
        result = validate_plan(domain, hp.problem, [*plan, put], describe=lambda lit: describe(hp, lit))
        assert not result.valid
        assert "StoveBurner_1" in result.message
    assert "already holds something" in validate_plan(
        domain, hp.problem, [*plan, GroundAction("putobject-slot", ("robot1", "pan_1", "stoveburner_1", "kind-pan",
                                                                     "kind-stoveburner"))],
        describe=lambda lit: describe(hp, lit)).message


def test_a_free_burner_and_its_knob_are_chosen() -> None:
    scene = stove()
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    put, switch = (ground_terminal_action(hp, scene, t)
                   for t in TerminalAction.parse_many("PutObject(Pan, StoveBurner); SwitchOn(StoveKnob)"))
    assert put.name == "putobject-slot" and put.args[2] == "stoveburner_2"
    assert switch.args[1] == "stoveknob_2"


def test_freeing_a_slot_by_picking_its_object_up() -> None:
    hp = problem_from_scene(stove(), DEFAULT_TEAM)
    steps = [GroundAction("gotoobject", ("robot1", "pot_1")),
             GroundAction("pickupobject", ("robot1", "pot_1", "stoveburner_1", _mass(hp, "pot_1"))),
             GroundAction("gotoobject", ("robot1", "countertop_1")),
             GroundAction("putobject", ("robot1", "pot_1", "countertop_1", "kind-pot", "kind-countertop")),
             GroundAction("gotoobject", ("robot1", "pan_1")),
             GroundAction("pickupobject", ("robot1", "pan_1", "countertop_1", _mass(hp, "pan_1"))),
             GroundAction("gotoobject", ("robot1", "stoveburner_1")),
             GroundAction("putobject-slot", ("robot1", "pan_1", "stoveburner_1", "kind-pan", "kind-stoveburner"))]
    assert validate_plan(load_domain("household"), hp.problem, steps).valid


def test_a_pan_goes_on_the_free_burner_in_thorsim() -> None:
    request = PlanRequest("Put the pan on the stove burner and switch it on", scene=stove(), execute=True)
    outcome, _ = plan_instruction(request, simulator=ThorSim(agent_count=len(DEFAULT_TEAM)))
    assert outcome.validation is not None and outcome.validation.valid
    assert outcome.execution is not None and not outcome.execution.failures, outcome.execution.failures
    burner = next(o for o in outcome.execution.final_objects if o["objectId"] == "StoveBurner|2")
    assert "Pan|1" in (burner["receptacleObjectIds"] or [])


def test_fry_an_egg_in_the_pan_on_floorplan14(data_dir: object) -> None:
    """The issue's case: it validated, then failed at PutObject(Pan, StoveBurner) with ER 0.74."""
    request = PlanRequest("Fry an egg in the pan", scene="FloorPlan14", execute=True)
    outcome, _ = plan_instruction(request)
    assert outcome.validation is not None and outcome.validation.valid
    assert outcome.execution is not None
    assert not outcome.execution.failures, [r.error for r in outcome.execution.failures]
    assert outcome.score is not None and outcome.score.complete


@pytest.mark.parametrize("kind", sorted(SINGLE_SLOT))
def test_every_single_slot_type_is_a_receptacle(kind: str) -> None:
    from scaleplan.world import knowledge

    assert knowledge.object_type(kind).receptacle
