"""The paper's two failure cases as scripted answers (tests/fixtures/scripted/*.json).

Each fixture's decompose answer leaves out one step (the cabinet is never opened; the knife is
still in hand when the lettuce slices are picked up). The model-driven stages must return those
plans exactly as answered - repairing them is the orchestrator's job in verified mode - and the
flaw must be real: replaying the plans in the PDDL model fails at the step after the gap.
"""

from __future__ import annotations

from typing import Any

import pytest

from prompted_cases import SCRIPTED, build_world, load_fixture
from scaleplan.domains import load_domain
from scaleplan.domains.household import to_ground_action
from scaleplan.llm import CallLog
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pddl.ground import GroundAction, apply
from scaleplan.pipeline import prompted
from scaleplan.pipeline.outcome import StageFailure, SubtaskPlan
from scaleplan.robots import DEFAULT_TEAM
from scaleplan.schedule import Step
from scaleplan.validator import validate_plan
from scaleplan.world.library import load_scene

FIXTURES = {
    "plunger_cabinet_light.json": ("bathroom", {"Plunger", "Cabinet", "LightSwitch"}),
    "sliced_lettuce_microwave.json": ("kitchen", {"Lettuce", "Knife", "Plate", "Microwave"}),
}


def test_every_scripted_fixture_is_covered() -> None:
    assert sorted(p.name for p in SCRIPTED.glob("*.json")) == sorted(FIXTURES)


def _run(name: str) -> tuple[Any, Any, Any, CallLog]:
    fixture = load_fixture(name)
    task = fixture["_task"][0]
    model = ScriptedModel.from_file(SCRIPTED / name)
    log = CallLog()
    scene_name, _ = FIXTURES[name]
    scene = load_scene(scene_name)
    proposal = prompted.propose(model, log, task["instruction"], load_domain("household"), scene)
    assert not isinstance(proposal, StageFailure), proposal
    world = build_world(scene_name, tuple(str(a) for a in proposal.terminal_actions), DEFAULT_TEAM)
    made = prompted.decompose(model, log, task["instruction"], proposal, world.filtered, world.hp)
    assert not isinstance(made, StageFailure), made
    subtasks, plans = made
    allocated = prompted.allocate(model, log, subtasks, plans, DEFAULT_TEAM, world.filtered, world.hp)
    assert not isinstance(allocated, StageFailure), allocated
    return world, subtasks, allocated, log


def _ground(world: Any, plans: tuple[SubtaskPlan, ...]) -> list[GroundAction]:
    state = world.hp.problem.init
    actions = []
    for plan in plans:
        for step in plan.steps:
            action = to_ground_action(world.hp, Step(0, plan.robots[0], step.skill, step.args), state)
            state = apply(world.domain, state, action)
            actions.append(action)
    return actions


@pytest.mark.parametrize("name", sorted(FIXTURES))
def test_fixture_objects_exist_in_its_scene(name: str) -> None:
    scene_name, needed = FIXTURES[name]
    assert load_fixture(name)["_task"][0]["scene"] == scene_name
    assert needed <= set(load_scene(scene_name).types)


@pytest.mark.parametrize("name", sorted(FIXTURES))
def test_decompose_returns_the_flawed_plan_faithfully(name: str) -> None:
    _world, subtasks, plans, log = _run(name)
    answer = load_fixture(name)["decompose"][0]["subtasks"]
    assert [s.id for s in subtasks] == [a["id"] for a in answer]
    for plan, written in zip(plans, answer, strict=True):
        assert [(s.skill, list(s.args)) for s in plan.steps] == [(w["skill"], w["args"]) for w in written["steps"]]
    assert [r.attempt for r in log.records] == [0, 0, 0]  # every answer passed the world checks at once


def test_plunger_plan_never_opens_the_cabinet() -> None:
    world, _subtasks, plans, _ = _run("plunger_cabinet_light.json")
    skills = [s.skill for p in plans for s in p.steps]
    assert "OpenObject" not in skills and "PutObject" in skills
    result = validate_plan(world.domain, world.hp.problem, _ground(world, plans))
    assert not result.valid
    assert result.failed_action is not None and result.failed_action.name == "putobject"
    assert any(str(u) == "(not (shut cabinet_1))" for u in result.unmet)


def test_lettuce_plan_keeps_the_knife_in_hand() -> None:
    world, subtasks, plans, _ = _run("sliced_lettuce_microwave.json")
    slicing = [str(s) for s in plans[1].steps]
    cut = slicing.index("SliceObject(lettuce_1)")
    assert slicing[cut + 1] == "PickupObject(LettuceSliced)"  # no PutObject(knife_1, ...) in between
    assert not any(s.startswith("PutObject(knife_1") for s in slicing)
    result = validate_plan(world.domain, world.hp.problem, _ground(world, plans))
    assert not result.valid
    assert result.failed_action is not None and result.failed_action.name == "pickupobject"
    assert result.failed_action.args[:2] == ("robot2", "lettuce_1")
    assert any(str(u) == "(handempty robot2)" for u in result.unmet)
    assert [str(g) for g in subtasks[1].goal] == ["(sliced lettuce_1)", "(in lettuce_1 plate_1)"]
