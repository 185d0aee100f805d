"""Every model-driven stage with scripted answers: a good answer passes; a wrong one gets one repair round
with the exact errors and passes when the second answer is good; it fails with a StageFailure when it stays bad."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

import pytest

from prompted_cases import INSTRUCTION, TEAM, allocated, decomposed, good, kitchen_world
from scaleplan.llm import CallLog
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pipeline import prompted
from scaleplan.pipeline.outcome import Proposal, Stage, StageFailure
from scaleplan.pipeline.prompted.propose import to_proposal


def call(stage: str, model: ScriptedModel, log: CallLog) -> Any:
    w = kitchen_world()
    proposal = to_proposal(good("propose"), w.scene)
    if stage == "propose":
        return prompted.propose(model, log, INSTRUCTION, w.domain, w.scene)
    if stage == "shallow_filter":
        return prompted.shallow_filter(model, log, INSTRUCTION, proposal, w.hp, w.scene)
    if stage == "decompose":
        return prompted.decompose(model, log, INSTRUCTION, proposal, w.filtered, w.hp)
    if stage == "decompose_allocate":
        return prompted.decompose_and_allocate(model, log, INSTRUCTION, proposal, w.filtered, w.hp, TEAM)
    if stage == "allocate":
        subtasks, plans = decomposed()
        return prompted.allocate(model, log, subtasks, plans, TEAM, w.filtered, w.hp)
    subtasks, plans_of = allocated()
    return prompted.integrate(model, log, subtasks, plans_of, TEAM, w.hp)


STAGE_OF = {"propose": Stage.PROPOSE, "shallow_filter": Stage.FILTER, "decompose": Stage.DECOMPOSE,
            "decompose_allocate": Stage.DECOMPOSE, "allocate": Stage.ALLOCATE, "integrate": Stage.INTEGRATE}


def _set(path: tuple[Any, ...], value: Any) -> Callable[[Any], Any]:
    def change(answer: Any) -> Any:
        target = answer
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
        return answer
    return change


def _append(path: tuple[Any, ...], value: Any) -> Callable[[Any], Any]:
    def change(answer: Any) -> Any:
        target = answer
        for key in path:
            target = target[key]
        target.append(value)
        return answer
    return change


# (stage, what is wrong, how to make the answer wrong, words the error must contain)
WRONG: list[tuple[str, str, Callable[[Any], Any], str]] = [
    ("propose", "hallucinated type", _set(("terminal_actions", 0, "args"), ["Banana", "Fridge"]), "'Banana'"),
    ("propose", "unknown skill", _set(("terminal_actions", 1, "skill"), "TeleportObject"),
     "'TeleportObject' is not a skill"),
    ("propose", "wrong arity", _set(("terminal_actions", 0, "args"), ["Apple"]),
     "PutObject takes an object and a receptacle"),
    ("propose", "goal type not in scene", _set(("goals", 0, "contains"), ["Pineapple"]), "'Pineapple'"),
    ("propose", "bad order index", _set(("terminal_actions", 1, "after"), [1]), "names no other terminal action"),
    ("shallow_filter", "hallucinated object", _append(("objects",), "banana_1"), "'banana_1' is not an object"),
    ("decompose", "hallucinated object", _set(("subtasks", 0, "steps", 0, "args"), ["Banana"]), "'Banana'"),
    ("decompose", "unknown skill", _set(("subtasks", 1, "steps", 0, "skill"), "FlyTo"), "'FlyTo' is not a skill"),
    ("decompose", "object outside the filtered problem", _set(("subtasks", 0, "steps", 0, "args"), ["bread_1"]),
     "'bread_1' is not an object or type of the filtered problem"),
    ("decompose", "skill the filtered domain lacks", _set(("subtasks", 0, "steps", 3, "skill"), "CleanObject"),
     "no action for CleanObject"),
    ("decompose", "unknown dependency", _set(("subtasks", 1, "depends_on"), ["s9"]), "'s9' is not a subtask id"),
    ("decompose", "dependency cycle", lambda a: _set(("subtasks", 1, "depends_on"), ["s1"])(
        _set(("subtasks", 0, "depends_on"), ["s2"])(a)), "cycle"),
    ("decompose", "malformed step (no args)", _set(("subtasks", 0, "steps", 1, "args"), []), "at least 1 item"),
    ("decompose_allocate", "robot that cannot lift", _set(("subtasks", 0, "robots"), ["weak"]), "weak cannot lift"),
    ("decompose_allocate", "hallucinated object", _set(("subtasks", 0, "steps", 0, "args"), ["Banana"]), "'Banana'"),
    ("allocate", "unknown robot", _set(("allocations", 1, "robots"), ["robot9"]), "'robot9' is not a robot"),
    ("allocate", "robot without the skill", _set(("allocations", 0, "robots"), ["robot2"]), "lack(s) the skill(s)"),
    ("allocate", "robot that cannot lift", _set(("allocations", 0, "robots"), ["weak"]), "weak cannot lift Apple"),
    ("allocate", "subtask left out", lambda a: {"allocations": a["allocations"][:1]}, "subtask s2 has no robots"),
    ("integrate", "robot without the skill", _set(("schedule", 3, "skill"), "PickupObject"),
     "robot2 lacks the skill PickupObject"),
    ("integrate", "hallucinated object", _set(("schedule", 4, "args"), ["Banana"]), "'Banana'"),
    ("integrate", "two steps at once", _set(("schedule", 2, "time"), 0), "already has a step at time 0"),
    ("integrate", "robot not allocated", _set(("schedule", 0, "robot"), "weak"), "weak was given no subtask"),
    ("integrate", "a subtask's step left out", lambda a: {"schedule": a["schedule"][:5] + a["schedule"][6:]},
     "subtask s1 step 4 OpenObject(Fridge) is missing"),
    ("integrate", "steps out of order", _set(("schedule", 2, "time"), 5), "subtask s1 step 3 GoToObject(Fridge)"),
    ("integrate", "a step by a robot not given the subtask",
     lambda a: _set(("schedule", 3, "time"), 9)(_set(("schedule", 3, "robot"), "robot1")(a)),
     "subtask s2 step 2 SwitchOff(lightswitch_1) is missing"),
]


@pytest.mark.parametrize("stage", sorted(STAGE_OF))
def test_good_answer_passes_first_time(stage: str) -> None:
    log = CallLog()
    result = call(stage, ScriptedModel({stage: [good(stage)]}), log)
    assert not isinstance(result, StageFailure), result
    assert [(r.attempt, r.errors) for r in log.records] == [(0, ())]
    assert log.records[0].stage == STAGE_OF[stage].value


@pytest.mark.parametrize(("stage", "what", "change", "words"), WRONG, ids=[f"{s}-{w}" for s, w, _, _ in WRONG])
def test_wrong_answer_is_repaired_once(stage: str, what: str, change: Callable[[Any], Any], words: str) -> None:
    log = CallLog()
    result = call(stage, ScriptedModel({stage: [change(good(stage)), good(stage)]}), log)
    assert not isinstance(result, StageFailure), result
    if isinstance(result, Proposal):  # the propose stage notes the checks that fired
        assert any(n.startswith("propose check: ") and words in n for n in result.notes), result.notes
        result = replace(result, notes=())
    assert result == call(stage, ScriptedModel({stage: [good(stage)]}), CallLog())
    first, second = log.records
    assert any(words in e for e in first.errors), first.errors
    assert second.attempt == 1 and second.errors == ()
    assert words in second.messages[-1].content  # the exact errors went back to the model


@pytest.mark.parametrize(("stage", "what", "change", "words"), WRONG, ids=[f"{s}-{w}" for s, w, _, _ in WRONG])
def test_answer_that_stays_wrong_is_a_stage_failure(stage: str, what: str, change: Callable[[Any], Any],
                                                    words: str) -> None:
    log = CallLog()
    result = call(stage, ScriptedModel({stage: [change(good(stage)), change(good(stage))]}), log)
    assert isinstance(result, StageFailure)
    assert result.stage is STAGE_OF[stage]
    assert words in result.message and "still wrong after repair" in result.message
    assert len(log.records) == 2


@pytest.mark.parametrize("stage", sorted(STAGE_OF))
def test_junk_text_is_a_stage_failure(stage: str) -> None:
    result = call(stage, ScriptedModel({stage: ["I think you should open the fridge.", "{\"half\": "]}), CallLog())
    assert isinstance(result, StageFailure)
    assert result.stage is STAGE_OF[stage]


def test_propose_returns_canonical_types_and_order() -> None:
    w = kitchen_world()
    answer = good("propose")
    answer["terminal_actions"][0]["args"] = ["apple", "FRIDGE"]
    answer["terminal_actions"][1]["after"] = [0]
    proposal = prompted.propose(ScriptedModel([answer]), CallLog(), INSTRUCTION, w.domain, w.scene)
    assert not isinstance(proposal, StageFailure)
    assert [str(a) for a in proposal.terminal_actions] == ["PutObject(Apple, Fridge)", "SwitchOff(LightSwitch)"]
    assert proposal.after == ((), (0,))
    assert [str(g) for g in proposal.goals] == ["Fridge contains Apple", "LightSwitch is OFF"]


def test_propose_prompt_is_shallow() -> None:
    """The propose prompt names object types, never object ids or PDDL object names."""
    w = kitchen_world()
    model = ScriptedModel([good("propose")])
    prompted.propose(model, CallLog(), INSTRUCTION, w.domain, w.scene)
    text = "\n".join(m.content for m in model.requests[0].messages)
    assert "Apple" in text and "LightSwitch" in text
    for obj in w.scene.objects:
        assert obj.object_id not in text
    for name in w.hp.types:
        assert name not in text


def test_decompose_goals_come_from_terminal_actions() -> None:
    subtasks, plans = decomposed()
    assert [s.id for s in subtasks] == ["s1", "s2"]
    assert [str(g) for g in subtasks[0].goal] == ["(in apple_1 fridge_1)"]
    assert [str(g) for g in subtasks[1].goal] == ["(not (toggled lightswitch_1))"]
    assert plans[1].steps[1].args == ("lightswitch_1",) and plans[0].robots == ()


def test_ambiguous_type_asks_for_the_object_name() -> None:
    """CounterTop names two objects of the kitchen: the model is told to use a PDDL name."""
    w = kitchen_world()
    answer = good("decompose")
    answer["subtasks"][0]["steps"].insert(0, {"skill": "GoToObject", "args": ["CounterTop"]})
    log = CallLog()
    result = prompted.decompose(ScriptedModel([answer, answer]), log, INSTRUCTION,
                                to_proposal(good("propose"), w.scene), w.filtered, w.hp)
    assert isinstance(result, StageFailure)
    assert "countertop_2" in result.message


def test_allocate_keeps_steps_and_adds_robots() -> None:
    _, plans_of = allocated()
    _, plans = decomposed()
    assert [p.robots for p in plans_of] == [("robot1",), ("robot2",)]
    assert [p.steps for p in plans_of] == [p.steps for p in plans]


def test_integrate_returns_timed_calls_in_order() -> None:
    subtasks, plans_of = allocated()
    w = kitchen_world()
    timed = prompted.integrate(ScriptedModel([good("integrate")]), CallLog(), subtasks, plans_of, TEAM, w.hp)
    assert not isinstance(timed, StageFailure)
    assert [(t, r, str(a)) for t, r, a in timed][:3] == [
        (0, "robot1", "GoToObject(Apple)"),
        (0, "robot2", "GoToObject(LightSwitch)"),
        (1, "robot1", "PickupObject(Apple)"),
    ]
    assert len(timed) == 7


def test_two_robots_may_lift_together_in_integrate() -> None:
    """weak alone cannot lift the apple; weak and robot1 picking it up at the same time can."""
    subtasks, plans_of = allocated()
    w = kitchen_world()
    from dataclasses import replace
    plans_of = (replace(plans_of[0], robots=("robot1", "weak")), plans_of[1])
    answer = good("integrate")
    answer["schedule"].insert(1, {"time": 1, "robot": "weak", "skill": "PickupObject", "args": ["Apple"]})
    alone = good("integrate")
    alone["schedule"][2]["robot"] = "weak"
    ok = prompted.integrate(ScriptedModel([answer]), CallLog(), subtasks, plans_of, TEAM, w.hp)
    assert not isinstance(ok, StageFailure), ok
    bad = prompted.integrate(ScriptedModel([alone, alone]), CallLog(), subtasks, plans_of, TEAM, w.hp)
    assert isinstance(bad, StageFailure) and "weak cannot lift Apple" in bad.message


def test_shallow_filter_returns_the_pddl_names() -> None:
    w = kitchen_world()
    chosen = prompted.shallow_filter(ScriptedModel([good("shallow_filter")]), CallLog(), INSTRUCTION,
                                     to_proposal(good("propose"), w.scene), w.hp, w.scene)
    assert chosen == frozenset({"apple_1", "fridge_1", "lightswitch_1", "countertop_2"})


def test_integrate_keeps_dependencies() -> None:
    """With s2 after s1, running them in parallel is an error; after s1's last step it is fine."""
    from dataclasses import replace

    subtasks, plans_of = allocated()
    w = kitchen_world()
    subtasks = (subtasks[0], replace(subtasks[1], depends_on=("s1",)))
    parallel = good("integrate")
    later = good("integrate")
    later["schedule"][1]["time"], later["schedule"][3]["time"] = 5, 6
    bad = prompted.integrate(ScriptedModel([parallel, parallel]), CallLog(), subtasks, plans_of, TEAM, w.hp)
    assert isinstance(bad, StageFailure)
    assert "subtask s2 starts at time 0, before subtask s1 it depends on has finished (time 4)" in bad.message
    ok = prompted.integrate(ScriptedModel([later]), CallLog(), subtasks, plans_of, TEAM, w.hp)
    assert not isinstance(ok, StageFailure), ok
    assert [t for t, r, _ in ok if r == "robot2"] == [5, 6]
