"""Objects inside a closed receptacle, directly or on a portable one in it, cannot be acted on until it is open."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

from domain_scenes import ONE_ROBOT, kitchen
from scaleplan.domains import load_domain
from scaleplan.domains.household import (
    GroundAction,
    HouseholdProblem,
    describe,
    goal_for,
    ground_terminal_action,
    problem_from_scene,
    to_ground_action,
    with_goal,
)
from scaleplan.graph.filtering import filter_problem
from scaleplan.pddl.model import Atom, Literal
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.schedule import Step
from scaleplan.task import TerminalAction
from scaleplan.validator import validate_plan
from scaleplan.world.scene import Scene, SceneObject

DOMAIN = load_domain("household")


def plate_in_cabinet() -> Scene:
    """The test kitchen with the Plate (an Egg on it) inside the closed Cabinet|1."""
    scene = kitchen()
    objects = [SceneObject("Plate|1", "Plate", (2, 0, 0), parent="Cabinet|1", mass=0.4) if o.object_id == "Plate|1"
               else o for o in scene.objects]
    objects.append(SceneObject("Egg|1", "Egg", (2, 0, 0), parent="Plate|1", mass=0.1))
    return dataclasses.replace(scene, objects=tuple(objects))


def _check(hp: HouseholdProblem, plan: Sequence[GroundAction]) -> str:
    result = validate_plan(DOMAIN, hp.problem, plan, describe=lambda lit: describe(hp, lit))
    return "valid" if result.valid else result.message


def _go(*items: str) -> list[GroundAction]:
    return [GroundAction("gotoobject", ("robot1", item)) for item in items]


OPEN = GroundAction("openobject", ("robot1", "cabinet_1"))
TOMATO_ONTO_PLATE = GroundAction("putobject-nested",
                                 ("robot1", "tomato_1", "plate_1", "kind-tomato", "kind-plate", "cabinet_1"))


def test_a_put_onto_a_plate_in_a_closed_cabinet_is_invalid_until_it_is_opened() -> None:
    hp = problem_from_scene(plate_in_cabinet(), ONE_ROBOT)
    pick = GroundAction("pickupobject", ("robot1", "tomato_1", "countertop_1", "mass-any"))
    closed = [*_go("tomato_1", "plate_1", "cabinet_1"), pick, TOMATO_ONTO_PLATE]
    assert "Cabinet_1 is closed" in _check(hp, closed), _check(hp, closed)
    assert _check(hp, [*closed[:4], OPEN, TOMATO_ONTO_PLATE]) == "valid"


def test_what_lies_on_a_plate_in_a_closed_cabinet_cannot_be_picked_up_or_sliced() -> None:
    hp = with_goal(problem_from_scene(plate_in_cabinet(), ONE_ROBOT), ())
    pick_egg = GroundAction("pickupobject-nested", ("robot1", "egg_1", "plate_1", "mass-any", "cabinet_1"))
    assert "Cabinet_1 is closed" in _check(hp, [*_go("egg_1"), pick_egg])
    assert _check(hp, [*_go("egg_1", "cabinet_1"), OPEN, pick_egg]) == "valid"
    # the plain pickup does not apply to a portable receptacle's contents: no way round the nested check
    assert _check(hp, [*_go("egg_1", "cabinet_1"), OPEN,
                       GroundAction("pickupobject", ("robot1", "egg_1", "plate_1", "mass-any"))]) != "valid"
    knife = [*_go("knife_1", "egg_1"), GroundAction("pickupobject", ("robot1", "knife_1", "countertop_1", "mass-any"))]
    slice_egg = GroundAction("sliceobject-nested",
                             ("robot1", "egg_1", "knife_1", "kind-egg", "kind-eggcracked", "plate_1", "cabinet_1"))
    assert "Cabinet_1 is closed" in _check(hp, [*knife, slice_egg])
    assert _check(hp, [*knife, *_go("cabinet_1"), OPEN, slice_egg]) == "valid"


def test_nothing_is_taken_out_of_a_closed_fridge_or_sliced_in_it() -> None:
    scene = kitchen()
    objects = [SceneObject("Lettuce|1", "Lettuce", (3, 0, 0), parent="Fridge|1", mass=0.3)
               if o.object_id == "Lettuce|1" else o for o in scene.objects]
    hp = problem_from_scene(dataclasses.replace(scene, objects=tuple(objects)), ONE_ROBOT)
    knife = [*_go("knife_1", "lettuce_1"), GroundAction("pickupobject", ("robot1", "knife_1", "countertop_1",
                                                                           "mass-any"))]
    slice_lettuce = GroundAction("sliceobject",
                                 ("robot1", "lettuce_1", "knife_1", "kind-lettuce", "kind-lettucesliced", "fridge_1"))
    assert "Fridge is closed" in _check(hp, [*knife, slice_lettuce])


def test_skill_steps_read_as_the_nested_actions() -> None:
    hp = problem_from_scene(plate_in_cabinet(), ONE_ROBOT)
    state = hp.problem.init | {Atom("holding", ("robot1", "tomato_1"))}
    assert to_ground_action(hp, Step(0, "robot1", "PutObject", ("Tomato|1", "Plate|1")), state) == TOMATO_ONTO_PLATE
    assert to_ground_action(hp, Step(0, "robot1", "PickupObject", ("Egg|1",))) == \
        GroundAction("pickupobject-nested", ("robot1", "egg_1", "plate_1", "mass-any", "cabinet_1"))


def test_the_planner_opens_the_cabinet_before_putting_onto_the_plate_in_it() -> None:
    scene = plate_in_cabinet()
    hp = problem_from_scene(scene, ONE_ROBOT)
    terminal = [ground_terminal_action(hp, scene, TerminalAction.parse_many("PutObject(Tomato, Plate)")[0])]
    goal = goal_for(hp, terminal)
    assert goal == (Literal(Atom("in", ("tomato_1", "plate_1"))),)
    filtered = filter_problem(DOMAIN, hp.problem, terminal, goal)
    assert "cabinet_1" in filtered.relevant_objects  # the filter keeps what encloses the plate
    for domain, problem in ((DOMAIN, with_goal(hp, goal).problem), (filtered.domain, filtered.problem)):
        result = PLANNERS["builtin"].solve(domain, problem, timeout=30)
        assert result.status is PlanStatus.SOLVED, result.message
        names = [a.name for a in result.plan]
        assert names.index("openobject") < names.index("putobject-nested")
        assert _check(hp, result.plan) == "valid"
