"""The model-backed propose stage cross-checked by the world's rules (errors) and the offline reading (hints).

Scripted model answers: an impossible placement is refused with what to do instead and repaired; a dropped part
of the instruction brings a coverage hint into one review round; a correct answer passes in one call with no
notes; junk still fails cleanly. Over the benchmark's ground truths (with SCALEPLAN_DATA) no world error fires.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest

from llm_server import ChatServer, answer_by_schema
from prompted_cases import GOOD, INSTRUCTION, good, kitchen_world
from scaleplan.bench.datasets import load_tasks
from scaleplan.llm import AskStatus, CallLog, ask
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pipeline import prompted
from scaleplan.pipeline.outcome import Mode, Proposal, Stage, StageFailure
from scaleplan.pipeline.prompted.cross_check import (
    OfflineReading,
    coverage_hints,
    placement_error,
    read_offline,
    state_error,
    world_errors,
)
from scaleplan.pipeline.prompted.propose import to_proposal
from scaleplan.pipeline.prompted.templates import load_template
from scaleplan.pipeline.report import outcome_json
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.task import GoalState
from scaleplan.world.library import load_scene


def action(skill: str, *args: str) -> dict[str, Any]:
    return {"skill": skill, "args": list(args), "after": []}


def goal(name: str, contains: tuple[str, ...] = (), state: str | None = None) -> dict[str, Any]:
    return {"name": name, "contains": list(contains), "state": state}


def answer(actions: list[dict[str, Any]], goals: list[dict[str, Any]], ungrounded: tuple[str, ...] = ()) -> Any:
    return {"terminal_actions": actions, "goals": goals, "ungrounded": list(ungrounded)}


def run(answers: list[Any], instruction: str = INSTRUCTION, **kw: Any) -> tuple[Proposal | StageFailure, CallLog,
                                                                              ScriptedModel]:
    w = kitchen_world()
    model, log = ScriptedModel({"propose": answers}), CallLog()
    return prompted.propose(model, log, instruction, w.domain, w.scene, **kw), log, model


POTATO_ON_BURNER = answer([action("PutObject", "Potato", "StoveBurner"), action("SwitchOn", "StoveKnob")],
                          [goal("StoveBurner", ("Potato",)), goal("Potato", state="COOKED")])
POTATO_IN_PAN = answer([action("PutObject", "Potato", "Pan"), action("PutObject", "Pan", "StoveBurner"),
                        action("SwitchOn", "StoveKnob")],
                       [goal("Pan", ("Potato",)), goal("StoveBurner", ("Pan",)), goal("Potato", state="COOKED")])


def test_an_impossible_placement_is_refused_with_what_to_do_and_repaired() -> None:
    proposal, log, model = run([POTATO_ON_BURNER, POTATO_IN_PAN], "Cook the potato on the stove")
    assert isinstance(proposal, Proposal)
    assert [str(a) for a in proposal.terminal_actions] == \
        ["PutObject(Potato, Pan)", "PutObject(Pan, StoveBurner)", "SwitchOn(StoveKnob)"]
    first, second = log.records
    wanted = "a Potato cannot go on a StoveBurner: put it in a Pan or Pot on the StoveBurner"
    assert f"terminal_actions[0]: {wanted}" in first.errors and f"goals[0]: {wanted}" in first.errors
    assert second.errors == () and wanted in model.requests[1].messages[-1].content
    assert any(n.startswith("propose check: terminal_actions[0]: a Potato cannot go") for n in proposal.notes)
    assert "propose: the model's answer was repaired" in proposal.notes


def test_an_impossible_placement_that_stays_is_a_stage_failure() -> None:
    proposal, log, _ = run([POTATO_ON_BURNER, POTATO_ON_BURNER], "Cook the potato on the stove")
    assert isinstance(proposal, StageFailure) and proposal.stage is Stage.PROPOSE
    assert "a Potato cannot go on a StoveBurner" in proposal.message and len(log) == 2


def test_a_state_the_type_cannot_have_is_an_error() -> None:
    wrong = answer([action("SwitchOff", "Apple")], [goal("Apple", state="OFF")])
    proposal, log, _ = run([wrong, good("propose")])
    assert isinstance(proposal, Proposal)
    assert "goals[0]: Apple cannot be switched on or off" in log.records[0].errors
    assert "terminal_actions[0]: Apple cannot be switched on or off" in log.records[0].errors


def test_a_dropped_part_of_the_instruction_draws_a_hint_in_one_review_round() -> None:
    only_apple = answer([action("PutObject", "Apple", "Fridge")], [goal("Fridge", ("Apple",))])
    proposal, log, model = run([only_apple, good("propose")])
    assert isinstance(proposal, Proposal)
    assert [str(g) for g in proposal.goals] == ["Fridge contains Apple", "LightSwitch is OFF"]
    assert [r.errors for r in log.records] == [(), ()]  # a hint is not an error
    review = model.requests[1].messages[-1].content
    assert "the instruction also mentions LightSwitch (offline reading: LightSwitch is OFF)" in review
    assert "not errors" in review and "return it unchanged" in review
    assert any(n.startswith("propose hint: the instruction also mentions LightSwitch") for n in proposal.notes)
    assert "propose: the model's answer was reviewed" in proposal.notes


def test_a_hint_need_not_be_obeyed() -> None:
    """The model may be right: an unchanged answer after the review stands, and the hint is shown only once."""
    only_apple = answer([action("PutObject", "Apple", "Fridge")], [goal("Fridge", ("Apple",))])
    proposal, log, _ = run([only_apple, only_apple])
    assert isinstance(proposal, Proposal) and len(log) == 2
    assert [str(g) for g in proposal.goals] == ["Fridge contains Apple"]


def test_a_review_that_breaks_a_good_answer_keeps_the_first() -> None:
    only_apple = answer([action("PutObject", "Apple", "Fridge")], [goal("Fridge", ("Apple",))])
    broken = answer([action("PutObject", "Apple", "Toaster")], [goal("Toaster", ("Apple",))])
    proposal, log, _ = run([only_apple, broken])
    assert isinstance(proposal, Proposal)
    assert [str(g) for g in proposal.goals] == ["Fridge contains Apple"]
    assert log.records[1].errors and any(n.startswith("propose hint:") for n in proposal.notes)


def test_hints_go_with_the_errors_when_the_answer_also_needs_repair() -> None:
    apple_in_toaster = answer([action("PutObject", "Apple", "Toaster")], [goal("Toaster", ("Apple",))])
    proposal, log, model = run([apple_in_toaster, good("propose")])
    assert isinstance(proposal, Proposal) and len(log) == 2
    repair = model.requests[1].messages[-1].content
    assert "an Apple cannot go in a Toaster: a Toaster takes only BreadSliced" in repair
    assert "the instruction also mentions LightSwitch" in repair


def test_a_correct_answer_passes_unchanged_with_no_hints() -> None:
    proposal, log, _ = run([good("propose")])
    assert proposal == to_proposal(good("propose"), kitchen_world().scene)
    assert proposal.notes == () and len(log) == 1 and log.records[0].errors == ()


def test_junk_still_fails_cleanly_and_draws_no_hints() -> None:
    proposal, _, model = run(["I would open the fridge.", '{"goals": '])
    assert isinstance(proposal, StageFailure) and proposal.stage is Stage.PROPOSE
    assert "still wrong after repair" in proposal.message
    assert "offline reading" not in model.requests[1].messages[-1].content
    off_schema = run([{"goals": "all of them"}, {"terminal_actions": 3}])[0]
    assert isinstance(off_schema, StageFailure)


def test_a_household_need_left_out_is_a_hint() -> None:
    reading = read_offline("I'm going to bed", load_scene("bedroom"))
    assert reading.needs and reading.needs[0][0] == "sleep"
    hints = coverage_hints(answer([], [goal("Bed", ("Pillow",))]), reading)
    assert any("household need 'sleep'" in h and "LightSwitch is OFF" in h for h in hints), hints


def test_a_part_beyond_the_simulator_is_a_hint_unless_the_answer_lists_it() -> None:
    reading = OfflineReading(beyond=("'launch the rocket': there is no rocket in AI2-THOR",))
    hints = coverage_hints(answer([], [goal("Fridge", ("Apple",))]), reading)
    assert len(hints) == 1 and "list its words in ungrounded" in hints[0]
    assert coverage_hints(answer([], [goal("Fridge", ("Apple",))], ("rocket",)), reading) == []


def test_without_the_offline_reader_the_checks_still_run_and_say_so() -> None:
    proposal, log, _ = run([POTATO_ON_BURNER, POTATO_IN_PAN], reading=OfflineReading(unavailable="no parser"))
    assert isinstance(proposal, Proposal) and len(log) == 2
    assert "propose: no offline cross-check (no parser)" in proposal.notes


@pytest.mark.parametrize(("held", "receptacle", "force", "words"), [
    ("Potato", "StoveBurner", True, "put it in a Pan or Pot on the StoveBurner"),
    ("Apple", "Toaster", True, "a Toaster takes only BreadSliced"),
    ("Fridge", "CounterTop", True, "Fridge cannot be picked up"),
    ("Apple", "LightSwitch", True, "a LightSwitch holds nothing"),
    ("Mug", "GarbageCan", False, "AI2-THOR's placement rules"),
])
def test_placement_errors_say_why(held: str, receptacle: str, force: bool, words: str) -> None:
    found = placement_error(held, receptacle, load_scene("kitchen"), force_action=force)
    assert found is not None and words in found


@pytest.mark.parametrize(("held", "receptacle", "force"), [
    ("Apple", "Fridge", True), ("Bread", "Toaster", True), ("Pan", "StoveBurner", True), ("Mug", "GarbageCan", True),
    ("Mug", "CoffeeMachine", False), ("Lettuce", "SinkBasin", False),
])
def test_allowed_placements_pass(held: str, receptacle: str, force: bool) -> None:
    assert placement_error(held, receptacle, load_scene("kitchen"), force_action=force) is None


@pytest.mark.parametrize(("type_name", "state", "possible"), [
    ("LightSwitch", GoalState.OFF, True), ("StoveBurner", GoalState.ON, True), ("Apple", GoalState.ON, False),
    ("Egg", GoalState.COOKED, True), ("Bread", GoalState.COOKED, True), ("Fridge", GoalState.SLICED, False),
    ("AppleSliced", GoalState.SLICED, True), ("Apple", GoalState.OPENED, False), ("Lettuce", GoalState.CLEANED, True),
    ("CounterTop", GoalState.PICKED, False), ("Mug", GoalState.FILLED, True), ("Apple", GoalState.EMPTY, False),
])
def test_state_errors_follow_the_type_flags(type_name: str, state: GoalState, possible: bool) -> None:
    assert (state_error(type_name, state) is None) is possible


def test_the_review_round_is_shown_once_in_ask() -> None:
    request = load_template("propose").request({"instruction": "x", "skills": "- SwitchOff(object)",
                                                "object_types": "LightSwitch"})
    calls: list[Any] = []

    def hints(value: Any) -> list[str]:
        calls.append(value)
        return ["look again"]

    result = ask(ScriptedModel([good("propose"), good("propose")]), request, stage="propose", hints=hints)
    assert result.status is AskStatus.REVIEWED and result.hints == ("look again",) and len(calls) == 1


def test_no_world_error_on_the_benchmark_ground_truths(data_dir: Path) -> None:
    """The checks refuse nothing the revised benchmark's own ground truth asks for (with forceAction, the default)."""
    for task in load_tasks(data_dir / "benchmarks" / "mat2-thor-r.jsonl").tasks:
        entries = [goal(g.name, g.contains, g.state.value if g.state else None) for g in task.goals]
        assert world_errors(answer([], copy.deepcopy(entries)), load_scene(task.floor_plan), force_action=True) == [], \
            task.id


def test_over_http_the_hint_reaches_the_model_and_the_notes_reach_the_json(monkeypatch: pytest.MonkeyPatch,
                                                                           tmp_path: Path) -> None:
    monkeypatch.setenv("SCALEPLAN_API_KEY", "sk-test-cross-check-0123456789")
    monkeypatch.setenv("SCALEPLAN_CACHE", str(tmp_path / "cache.sqlite"))
    only_apple = answer([action("PutObject", "Apple", "Fridge")], [goal("Fridge", ("Apple",))])
    script = {stage: [good(stage)] for stage in GOOD}
    script["propose"] = [only_apple, good("propose")]
    with ChatServer(answer_by_schema(script)) as server:
        outcome, _ = plan_instruction(PlanRequest(INSTRUCTION, scene="kitchen", llm="openai:test-model",
                                                  base_url=server.url, mode=Mode.VERIFIED))
        bodies = [r.body for r in server.received]
    assert outcome.failure is None, outcome.failure
    assert outcome.proposal is not None and len(outcome.proposal.goals) == 2
    review = bodies[1]["messages"][-1]["content"]
    assert "the instruction also mentions LightSwitch" in review
    notes = outcome_json(outcome)["notes"]
    assert any(n.startswith("propose hint: the instruction also mentions LightSwitch") for n in notes)
    assert "propose: the model's answer was reviewed" in notes


def test_a_goal_may_hold_a_thing_through_a_carrier_it_also_lists() -> None:
    """Goal containment is recursive: the Potato in the Pot on the StoveBurner is fine; alone it is not."""
    kitchen = load_scene("kitchen")
    carried = answer([], [goal("StoveBurner", ("Pot", "Potato"))])
    assert world_errors(carried, kitchen, force_action=True) == []
    alone = world_errors(answer([], [goal("StoveBurner", ("Potato",))]), kitchen, force_action=True)
    assert alone == ["goals[0]: a Potato cannot go on a StoveBurner: put it in a Pan or Pot on the StoveBurner"]


def test_a_review_round_without_an_answer_keeps_the_first() -> None:
    """A script (or server) with no answer left for the optional review round does not lose the valid answer."""
    only_apple = answer([action("PutObject", "Apple", "Fridge")], [goal("Fridge", ("Apple",))])
    proposal, log, _ = run([only_apple])
    assert isinstance(proposal, Proposal) and [str(g) for g in proposal.goals] == ["Fridge contains Apple"]
    assert any("the review round got no answer" in n and "no answer left" in n for n in proposal.notes)
    assert log.records[-1].failure


def test_an_answer_wrong_only_in_what_the_simulator_allows_fails_as_impossible() -> None:
    from scaleplan.pipeline.outcome import FailureReason

    plate = answer([action("SliceObject", "Plate")], [goal("Plate", state="SLICED")])
    proposal, _, _ = run([plate, plate], "Slice the plate")
    assert isinstance(proposal, StageFailure) and proposal.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR
    still_unknown = answer([action("SliceObject", "Banana")], [goal("Plate", state="SLICED")])
    proposal, _, _ = run([still_unknown, still_unknown], "Slice the plate")
    assert isinstance(proposal, StageFailure) and proposal.reason is None
