"""Outcomes in the user's words (issue 11, part 5): goals AI2-THOR cannot reach, teams too weak or lacking a
skill, and pieces named as pieces in the schedule, the subtasks, plan.json and the printed output."""

from __future__ import annotations

import json
from io import StringIO
from pathlib import Path

import pytest
from rich.console import Console

from scaleplan.bench.jobs import Cause
from scaleplan.bench.results import failure_cause
from scaleplan.domains import household, load_domain
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pddl.model import Atom, Literal
from scaleplan.pipeline.explain import ANYONE, beyond_the_simulator, beyond_the_team
from scaleplan.pipeline.outcome import FailureReason, PlanOutcome, Stage
from scaleplan.pipeline.report import outcome_json, render_outcome
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.robots import DEFAULT_TEAM, Robot
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world.library import load_scene

WEAK_TEAM = (Robot("arm", frozenset({"GoToObject", "PickupObject", "PutObject", "OpenObject", "CloseObject"}), 0.5),
             Robot("little", frozenset({"GoToObject", "PickupObject", "PutObject"}), 0.02))


def _printed(outcome: PlanOutcome) -> str:
    out = StringIO()
    render_outcome(Console(file=out, width=200, color_system=None), outcome)
    return out.getvalue()


def _goals_only(scene: str, *goals: GoalEntry) -> PlanOutcome:
    """The goals handed straight to planning (as a model's proposal or a benchmark's ground truth would be)."""
    return plan_instruction(PlanRequest("x", scene=scene, goals=goals, oracle_goals=True))[0]


# -- 1. goals AI2-THOR cannot reach --------------------------------------------------------------------------

@pytest.mark.parametrize(("scene", "goal", "said"), [
    ("kitchen", GoalEntry("CounterTop", (), GoalState.CLEANED), "CounterTop_1 is not dirty; CounterTop_1 cannot be "
     "picked up"),
    ("kitchen", GoalEntry("Plate", (), GoalState.SLICED), "Plate cannot be sliced"),
    ("kitchen", GoalEntry("Toaster", ("Pot",)), "a Pot cannot be put in/on a Toaster"),
    ("living_room", GoalEntry("HousePlant", (), GoalState.FILLED), "nothing in this scene is a sink or bathtub basin"),
])
def test_a_goal_the_simulator_cannot_reach_says_why(scene: str, goal: GoalEntry, said: str) -> None:
    outcome = _goals_only(scene, goal)
    assert outcome.failure is not None and outcome.failure.stage is Stage.DECOMPOSE
    assert outcome.failure.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR
    assert "is not something robots can do in AI2-THOR" in outcome.failure.message
    assert said in outcome.failure.message, outcome.failure.message
    assert "no action can make" not in outcome.failure.message
    assert outcome_json(outcome)["failure"]["reason"] == "impossible-in-simulator"
    assert failure_cause(outcome, None, None) is Cause.IMPOSSIBLE


def test_an_instruction_asking_for_the_impossible_is_explained() -> None:
    outcome, _ = plan_instruction(PlanRequest("Clean the table", scene="kitchen"))
    assert outcome.failure is not None and outcome.failure.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR
    assert "'CounterTop_1 has been washed'" in outcome.failure.message
    assert "failed at decompose: making 'CounterTop_1 has been washed' true is not something" in _printed(outcome)


def test_a_models_answer_about_an_impossible_goal_fails_for_the_real_reason() -> None:
    def step(skill: str, *args: str) -> dict[str, object]:
        return {"skill": skill, "args": list(args)}

    script = {
        "propose": [{"terminal_actions": [{"skill": "SliceObject", "args": ["Plate"], "after": []}],
                     "goals": [{"name": "Plate", "contains": [], "state": "SLICED"}], "ungrounded": []}] * 2,
        "decompose": [{"subtasks": [{"id": "s1", "description": "slice the plate", "depends_on": [],
                                     "terminal_actions": [step("SliceObject", "Plate")],
                                     "steps": [step("GoToObject", "Plate"), step("SliceObject", "Plate")]}]}] * 2,
        "allocate": [{"allocations": [{"subtask": "s1", "robots": ["robot1"]}]}] * 2,
    }
    outcome, _ = plan_instruction(PlanRequest("Slice the plate", scene="kitchen", llm="scripted:x"),
                                  model=ScriptedModel(script))
    assert outcome.failure is not None and outcome.failure.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR
    # the propose stage's world check refuses it from the type table (a Plate is not sliceable)
    assert outcome.failure.stage is Stage.PROPOSE
    assert "goals[0]: Plate cannot be sliced" in outcome.failure.message
    assert "terminal_actions[0]: Plate cannot be sliced" in outcome.failure.message


def test_reachable_goals_are_not_called_impossible() -> None:
    scene = load_scene("kitchen")
    hp = household.problem_from_scene(scene, (ANYONE,))
    apple, mug = (hp.pddl_names[next(o.object_id for o in scene.objects if o.object_type == t)] for t in ("Apple",
                                                                                                        "Mug"))
    goal = [Literal(Atom("sliced", (apple,))), Literal(Atom("filled", (mug,)))]
    domain = load_domain("household")
    assert beyond_the_simulator(domain, scene, goal) == ()
    assert beyond_the_team(domain, scene, DEFAULT_TEAM, goal) == ()


def test_a_houseplant_on_a_real_kitchen_cannot_be_filled_because_it_cannot_be_carried(data_dir: Path) -> None:
    outcome = _goals_only("FloorPlan1", GoalEntry("HousePlant", (), GoalState.FILLED))
    assert outcome.failure is not None and outcome.failure.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR
    assert outcome.failure.message == ("making 'HousePlant is filled' true is not something robots can do in "
                                       "AI2-THOR: HousePlant cannot be picked up")


# -- 2. capacity and skills, with the numbers ----------------------------------------------------------------

def test_an_object_too_heavy_for_the_team_names_masses_and_capacities() -> None:
    outcome, _ = plan_instruction(PlanRequest("Put the pot in the sink", scene="kitchen", robots=WEAK_TEAM))
    assert outcome.failure is not None and outcome.failure.reason is FailureReason.BEYOND_THE_TEAM
    assert ("Pot weighs 0.57 kg; robot 'arm' lifts 0.5 kg, robot 'little' lifts 0.02 kg; no two robots together "
            "can lift it: the strongest pair, 'arm' and 'little', lifts 0.52 kg") in outcome.failure.message
    assert failure_cause(outcome, None, None) is Cause.ALLOCATION


def test_a_skill_no_robot_has_is_named_with_the_teams_skills() -> None:
    outcome, _ = plan_instruction(PlanRequest("Slice the apple", scene="kitchen", robots=WEAK_TEAM))
    assert outcome.failure is not None and outcome.failure.reason is FailureReason.BEYOND_THE_TEAM
    assert ("no robot on this team can SliceObject (arm: GoToObject, PickupObject, PutObject, OpenObject, "
            "CloseObject; little: GoToObject, PickupObject, PutObject)") in outcome.failure.message
    assert "no robot on this team can BreakObject" not in outcome.failure.message  # missing, but not needed


def test_a_strong_enough_pair_is_not_reported_too_weak() -> None:
    pair = (Robot("a", frozenset({"GoToObject", "PickupObject", "PutObject"}), 0.3),
            Robot("b", frozenset({"GoToObject", "PickupObject", "PutObject"}), 0.3))
    outcome, _ = plan_instruction(PlanRequest("Put the pot in the sink", scene="kitchen", robots=pair))
    assert outcome.failure is None, outcome.failure


# -- 3. pieces named as pieces -------------------------------------------------------------------------------

def test_slices_are_named_as_pieces_in_schedule_subtasks_and_plan_json() -> None:
    outcome, artefacts = plan_instruction(PlanRequest("Slice the tomato, then put the slices on a plate",
                                                      scene="kitchen", execute=True))
    assert outcome.score is not None and outcome.score.complete
    assert [s.description for s in outcome.subtasks] == ["SliceObject(Tomato)", "PutObject(TomatoSliced, Plate)"]
    steps = json.loads(artefacts["plan.json"])["steps"]
    calls = [s["call"] for s in steps]
    assert calls[calls.index("SliceObject(Tomato)") + 1:].count("PickupObject(TomatoSliced_0)") == 1
    assert "PutObject(TomatoSliced_0, Plate)" in calls and "PickupObject(Tomato)" not in calls
    picked = next(s for s in steps if s["call"] == "PickupObject(TomatoSliced_0)")
    assert picked["primitives"][0]["piece"]["recorded"].endswith("|TomatoSliced_0")
    assert picked["args"][0].startswith("Tomato|") and "|TomatoSliced" not in picked["args"][0]  # resolved at run time
    printed = _printed(outcome)
    assert "PickupObject(TomatoSliced_0)" in printed and "PickupObject(Tomato)" not in printed
    assert {"PickupObject(TomatoSliced_0)", "PutObject(TomatoSliced_0, Plate)"} <= {
        s["call"] for s in outcome_json(outcome)["schedule"]}


def test_a_cracked_egg_is_picked_up_as_its_piece() -> None:
    outcome, artefacts = plan_instruction(PlanRequest("Crack the egg and put it in the pan", scene="kitchen",
                                                      execute=True))
    assert outcome.execution is not None and outcome.execution.first_failure is None, outcome.execution.first_failure
    assert outcome.score is not None and outcome.score.complete
    calls = [s["call"] for s in json.loads(artefacts["plan.json"])["steps"]]
    assert "PickupObject(EggCracked_0)" in calls and "PutObject(EggCracked_0, Pan)" in calls


@pytest.mark.parametrize(("text", "reason"), [
    ("Wake me up at 7", "keep time"),
    ("Could you charge my phone?", "charging"),
    ("Hoover the rug, please", "floors"),
])
def test_a_request_ai2thor_cannot_express_is_said_so_not_left_as_not_understood(text: str, reason: str) -> None:
    outcome = plan_instruction(PlanRequest(text, scene="living_room"))[0]
    assert outcome.failure is not None and outcome.failure.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR
    assert "not something these robots can do in AI2-THOR" in outcome.failure.message
    assert reason in outcome.failure.message
    assert outcome.proposal is not None and not outcome.proposal.ungrounded


def test_beside_a_real_request_it_makes_the_outcome_partial_in_the_users_words() -> None:
    outcome = plan_instruction(PlanRequest("Turn off the TV and then set an alarm for six", scene="living_room",
                                           execute=True))[0]
    assert outcome.ok and outcome.partial
    assert outcome.proposal is not None and [str(g) for g in outcome.proposal.goals] == ["Television is OFF"]
    data = outcome_json(outcome)
    assert data["understanding"] == "partial" and data["not_understood"] == []
    assert data["beyond_the_simulator"] and data["beyond_the_simulator"][0].startswith("'set an alarm for six'")
    assert "cannot be done in AI2-THOR" in _printed(outcome)
