"""End to end on the built-in scenes with the offline reasoner: plan, validate, execute in ThorSim, meet the goals."""

from __future__ import annotations

import pytest

from scaleplan.pipeline.outcome import Mode, Stage
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction

INSTRUCTIONS = [
    ("kitchen", "Put the apple in the fridge and switch off the light"),
    ("kitchen", "Slice the tomato, then put the slices on a plate"),
    ("kitchen", "Wash the mug and make coffee"),
    ("kitchen", "Toast a slice of bread"),
    ("kitchen", "Microwave the potato"),
    ("kitchen", "Throw the egg in the trash"),
    ("kitchen", "Put a plate of sliced lettuce into the microwave"),
    ("kitchen", "Open the fridge"),
    ("kitchen", "Wash the plate and put it in the cabinet"),
    ("living_room", "Turn on the TV and put the remote on the sofa"),
    ("living_room", "Put the book and the cellphone in the box"),
    ("living_room", "Break the vase"),
    ("bedroom", "Put the pencil and the pen in the drawer"),
    ("bedroom", "Put the cloth in the laundry hamper and switch off the desk lamp"),
    ("bathroom", "Put the plunger in the cabinet and turn off the light"),
    ("bathroom", "Put the soap bar in the sink and hang the towel"),
]


@pytest.mark.parametrize(("scene", "instruction"), INSTRUCTIONS)
def test_instruction_plans_validates_and_meets_its_goals(scene: str, instruction: str) -> None:
    outcome, artefacts = plan_instruction(PlanRequest(instruction, scene=scene, execute=True))
    assert outcome.failure is None, outcome.failure
    assert outcome.validation is not None and outcome.validation.valid, outcome.validation
    assert outcome.execution is not None and outcome.execution.first_failure is None, outcome.execution.first_failure
    assert outcome.score is not None and outcome.score.complete, outcome.score
    assert outcome.filtered is not None and outcome.filtered.object_ratio < 0.5
    assert {"plan.json", "plan.py", "domain.pddl", "problem.pddl", "calls.jsonl"} <= set(artefacts)


def test_independent_subtasks_run_in_parallel_on_two_robots() -> None:
    outcome, _ = plan_instruction(PlanRequest("Put the apple in the fridge and switch off the light", execute=True))
    assert outcome.schedule is not None
    assert len(outcome.schedule.robots) >= 2  # a third may open the fridge meanwhile
    sequential = sum(1 for _ in outcome.schedule.steps)
    assert outcome.schedule.makespan < sequential


def test_the_same_request_gives_the_same_plan() -> None:
    request = PlanRequest("Slice the tomato, then put the slices on a plate")
    first, a = plan_instruction(request)
    second, b = plan_instruction(request)
    assert first.schedule == second.schedule
    assert a["plan.json"] == b["plan.json"] and a["plan.py"] == b["plan.py"]


def test_nonsense_fails_at_propose_with_the_words() -> None:
    outcome, _ = plan_instruction(PlanRequest("florp the zorblax", mode=Mode.VERIFIED))
    assert outcome.failure is not None and outcome.failure.stage is Stage.PROPOSE


def test_an_object_missing_from_the_scene_is_reported_not_planned() -> None:
    outcome, _ = plan_instruction(PlanRequest("Put the toilet paper in the fridge", scene="kitchen"))
    assert outcome.failure is not None and outcome.failure.stage is Stage.PROPOSE
    assert "toilet paper" in outcome.failure.message
    assert outcome.proposal is not None and "toilet paper" in outcome.proposal.ungrounded
    assert outcome.schedule is None


REAL_SCENE_INSTRUCTIONS = [
    ("FloorPlan1", "Grab the mug, rinse it and leave it in the sink"),
    ("FloorPlan1", "Chop the potato and fry the pieces in the pan"),
    ("FloorPlan1", "Take the egg out of the fridge and put it on the counter"),
    ("FloorPlan201", "Switch on the television and then put the remote control on the armchair"),
    ("FloorPlan301", "Open the laptop and turn it on"),
    ("FloorPlan401", "Throw away the toilet paper and switch off the light"),
    ("FloorPlan10", "Slice the bread, toast a slice, and put it on a plate"),
]


@pytest.mark.parametrize(("scene", "instruction"), REAL_SCENE_INSTRUCTIONS)
def test_instruction_on_a_real_ithor_scene(data_dir: object, scene: str, instruction: str) -> None:
    from scaleplan.world.library import load_scene

    outcome, _ = plan_instruction(PlanRequest(instruction, scene=load_scene(scene), execute=True))
    assert outcome.failure is None, outcome.failure
    assert outcome.score is not None and outcome.score.complete, outcome.score


def test_a_goal_that_already_holds_says_so() -> None:
    outcome, _ = plan_instruction(PlanRequest("Close the fridge", scene="kitchen", execute=True))
    assert outcome.failure is None and not outcome.timed_plan
    assert "already true: Fridge is CLOSED - nothing to do" in outcome.notes
