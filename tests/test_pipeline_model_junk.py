"""Whatever a model answers, the pipeline returns a PlanOutcome: a recorded StageFailure or a checked plan.

A scripted model answers each stage (keyed by ``request.schema_name``) with a value drawn
by hypothesis: random JSON, or answers shaped like the stage's schema but with
hallucinated objects, unknown skills and robots, wrong arities, odd times, duplicated
ids, dependency cycles, empty lists and very long strings, mixed with pieces of a good
answer so runs also reach the later stages. Nothing may escape ``plan_instruction`` but
a ModelError; a produced schedule uses only known skills and team robots, and in
verified mode it validates.
"""

from __future__ import annotations

import ast
import os
from functools import cache
from typing import Any

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from llm_server import ChatServer, Reply
from scaleplan.domains import load_domain
from scaleplan.domains.household import problem_from_scene
from scaleplan.errors import ModelError, ModelUnreachableError
from scaleplan.llm import CallLog, make_model
from scaleplan.llm.protocol import ModelRequest
from scaleplan.llm.schema import NoJSONError, extract_json
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pipeline import prompted
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Stage, StageFailure
from scaleplan.pipeline.relevance import filter_task, ground_proposal
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.robots import DEFAULT_TEAM, SKILLS
from scaleplan.world.library import BUILTIN_SCENES, load_scene

ROBOTS = tuple(r.name for r in DEFAULT_TEAM)
LONG = "x" * 5000
BOGUS_NAMES = ("Banana", "Unicorn", "robot9", "", " ", LONG, "apple_99", "Fridge|1", "$x {y}", "__import__('os')")
TEXTS = ("", "not json", "{", "[]", "null", '{"subtasks": [}', LONG, "Sure: " + "[" * 5000, "[" * 900 + "]" * 900,
         '{"a": ' * 2000 + "1" + "}" * 2000, "```json\n{}\n```", "NaN", '{"x": Infinity}')
BOGUS_SKILLS = ("Fly", "pickupobject", "Teleport", "", LONG, "GoToObject ", "exec")


@cache
def scene_names(scene: str) -> tuple[str, ...]:
    """Types, PDDL names and scene ids of one scene (real names a model might use)."""
    loaded = load_scene(scene)
    hp = problem_from_scene(loaded, DEFAULT_TEAM)
    return tuple(sorted({*loaded.types, *hp.types, *(o.object_id for o in loaded.objects)}))


def _unique_type(scene: str, flag: str) -> str:
    loaded = load_scene(scene)
    types = [o.object_type for o in loaded.objects if flag in o.flags]
    return next(t for t in sorted(types) if len(loaded.of_type(t)) == 1)


@cache
def good_answers(scene: str) -> dict[str, Any]:
    """Good answers for "put the <thing> in the garbage can and turn off the light" (every built-in scene has both)."""
    thing = _unique_type(scene, "pickupable")

    def step(skill: str, *args: str) -> dict[str, Any]:
        return {"skill": skill, "args": list(args)}

    put, off = step("PutObject", thing, "GarbageCan"), step("SwitchOff", "LightSwitch")
    subtasks = [
        {"id": "s1", "description": f"put the {thing} in the garbage can", "depends_on": [],
         "terminal_actions": [put], "steps": [step("GoToObject", thing), step("PickupObject", thing),
                                              step("GoToObject", "GarbageCan"), put]},
        {"id": "s2", "description": "turn off the light", "depends_on": [], "terminal_actions": [off],
         "steps": [step("GoToObject", "LightSwitch"), off]},
    ]
    robots = {"s1": ["robot1"], "s2": ["robot3"]}
    return {
        "propose": {"terminal_actions": [dict(put, after=[]), dict(off, after=[])],
                    "goals": [{"name": "GarbageCan", "contains": [thing], "state": None},
                              {"name": "LightSwitch", "contains": [], "state": "OFF"}], "ungrounded": []},
        "shallow_filter": {"objects": [thing, "GarbageCan", "LightSwitch"]},
        "decompose": {"subtasks": subtasks},
        "allocate": {"allocations": [{"subtask": k, "robots": v} for k, v in robots.items()]},
        "decompose_allocate": {"subtasks": [dict(s, robots=robots[s["id"]]) for s in subtasks]},
        "integrate": {"schedule": [dict(s, time=t, robot="robot1") for t, s in enumerate(subtasks[0]["steps"])]
                      + [dict(s, time=t, robot="robot3") for t, s in enumerate(subtasks[1]["steps"])]},
    }


def instruction_for(scene: str) -> str:
    return f"put the {_unique_type(scene, 'pickupable').lower()} in the garbage can and turn off the light"


json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-10**12, 10**12) | st.floats(allow_nan=False) | st.text(max_size=20),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=10), children, max_size=4),
    max_leaves=15,
)


def names(scene: str) -> st.SearchStrategy[str]:
    return st.sampled_from(scene_names(scene)) | st.sampled_from(BOGUS_NAMES) | st.text(max_size=12)


def skills() -> st.SearchStrategy[str]:
    return st.sampled_from(SKILLS) | st.sampled_from(BOGUS_SKILLS)


def call(scene: str) -> st.SearchStrategy[dict[str, Any]]:
    return st.fixed_dictionaries({"skill": skills(), "args": st.lists(names(scene), max_size=3)})


def ids() -> st.SearchStrategy[str]:
    return st.sampled_from(("s1", "s2", "s3", "", LONG[:60]))


def subtask(scene: str, *, with_robots: bool) -> st.SearchStrategy[dict[str, Any]]:
    fields: dict[str, st.SearchStrategy[Any]] = {
        "id": ids(),
        "description": st.text(max_size=10) | st.just(LONG),
        "depends_on": st.lists(ids(), max_size=3),
        "terminal_actions": st.lists(call(scene), max_size=2),
        "steps": st.lists(call(scene), max_size=6),
    }
    if with_robots:
        fields["robots"] = st.lists(st.sampled_from(ROBOTS) | st.sampled_from(BOGUS_NAMES), max_size=3)
    return st.fixed_dictionaries(fields)


def shaped(scene: str, schema: str) -> st.SearchStrategy[Any]:
    """An answer of the stage's schema shape, with random (often hallucinated) content."""
    if schema == "propose":
        action = st.fixed_dictionaries({
            "skill": skills(), "args": st.lists(names(scene), max_size=3),
            "after": st.lists(st.integers(-3, 10**9), max_size=3)})
        goal = st.fixed_dictionaries({
            "name": names(scene), "contains": st.lists(names(scene), max_size=2),
            "state": st.sampled_from((None, "OFF", "ON", "OPENED", "SLICED", "PICKED", "EMPTY", "bogus"))})
        return st.fixed_dictionaries({"terminal_actions": st.lists(action, max_size=3),
                                      "goals": st.lists(goal, max_size=3),
                                      "ungrounded": st.lists(st.text(max_size=8), max_size=2)})
    if schema == "shallow_filter":
        return st.fixed_dictionaries({"objects": st.lists(names(scene), max_size=6)})
    if schema in ("decompose", "decompose_allocate"):
        return st.fixed_dictionaries({"subtasks": st.lists(subtask(scene, with_robots=schema != "decompose"),
                                                           max_size=4)})
    if schema == "allocate":
        entry = st.fixed_dictionaries({
            "subtask": ids(), "robots": st.lists(st.sampled_from(ROBOTS) | st.sampled_from(BOGUS_NAMES), max_size=3)})
        return st.fixed_dictionaries({"allocations": st.lists(entry, max_size=4)})
    if schema == "integrate":
        step = st.fixed_dictionaries({
            "time": st.integers(-5, 10**12), "robot": st.sampled_from(ROBOTS) | st.sampled_from(BOGUS_NAMES),
            "skill": skills(), "args": st.lists(names(scene), max_size=3)})
        return st.fixed_dictionaries({"schedule": st.lists(step, max_size=6)})
    return json_values


def mutated(data: st.DataObject, value: Any, scene: str) -> Any:
    """``value`` with some leaves replaced by hallucinated names, skills or junk, and list items dropped or doubled."""
    if isinstance(value, dict):
        return {k: mutated(data, v, scene) for k, v in value.items()}
    if isinstance(value, list):
        items = [mutated(data, v, scene) for v in value]
        edit = data.draw(st.sampled_from(("keep", "keep", "keep", "drop", "double", "empty", "reverse")))
        if edit == "drop" and items:
            del items[data.draw(st.integers(0, len(items) - 1))]
        elif edit == "double" and items:
            items.append(items[data.draw(st.integers(0, len(items) - 1))])
        elif edit == "empty":
            items = []
        elif edit == "reverse":
            items.reverse()
        return items
    if data.draw(st.integers(0, 5)) > 0:
        return value
    if isinstance(value, str):
        return data.draw(names(scene) | skills() | ids() | st.sampled_from(ROBOTS) | json_values)
    return data.draw(json_values | st.integers(-10**12, 10**12))


def answer(data: st.DataObject, scene: str, schema: str) -> Any:
    kind = data.draw(st.sampled_from(("good", "good", "good", "mutated", "mutated", "mutated", "shaped", "shaped",
                                      "json", "text", "error")), label=f"{schema} answer kind")
    good = good_answers(scene).get(schema)
    if good is not None and kind == "good":
        return good
    if good is not None and kind == "mutated":
        return mutated(data, good, scene)
    if kind == "text":
        return data.draw(st.sampled_from(TEXTS) | st.text(max_size=30))
    if kind == "error":
        raise ModelUnreachableError("scripted: the server timed out")
    if kind == "json":
        return data.draw(json_values)
    return data.draw(shaped(scene, schema))


def scripted(data: st.DataObject, scene: str) -> ScriptedModel:
    def reply(request: ModelRequest) -> Any:
        return answer(data, scene, request.schema_name)

    return ScriptedModel(reply, name="junk")


def check_outcome(outcome: PlanOutcome, mode: Mode) -> None:
    assert isinstance(outcome, PlanOutcome)
    event(f"failed at {outcome.failure.stage.value}" if outcome.failure else "planned")
    if outcome.failure is not None:
        assert isinstance(outcome.failure.stage, Stage)
        assert outcome.failure.message.strip()
        return
    assert outcome.schedule is not None, "no failure, so there must be a schedule"
    team = {r.name for r in DEFAULT_TEAM}
    for step in outcome.schedule.steps:
        assert step.skill in SKILLS, step
        assert step.robot in team, step
    if mode is Mode.VERIFIED:
        assert outcome.validation is not None and outcome.validation.valid
        # A goal the domain cannot express (two apples in a one-apple scene) is left out with a note, not planned:
        # then the plan is valid for the rest and the score says what is unmet.
        left_out = any("not expressible" in note for note in outcome.notes)
        assert outcome.score is None or outcome.score.complete or left_out, (outcome.score, outcome.proposal,
                                                                             outcome.subtasks)


def run(data: st.DataObject, request: PlanRequest) -> None:
    try:
        outcome, artefacts = plan_instruction(request, model=scripted(data, str(request.scene)))
    except ModelError as exc:  # only the server's own failure may escape; junk answers are recorded failures
        assert isinstance(exc, ModelUnreachableError) and "scripted: the server timed out" in str(exc), exc
        event("model error")
        return
    check_outcome(outcome, request.mode)
    assert "calls.jsonl" in artefacts
    if "plan.py" in artefacts:  # the script holds the schedule as data; no model text reaches it
        ast.parse(artefacts["plan.py"])
        assert "__import__" not in artefacts["plan.py"] and "$x {y}" not in artefacts["plan.py"]


def examples(default: int) -> int:
    """``default``, or $JUNK_EXAMPLES for a longer hunt (e.g. JUNK_EXAMPLES=2000)."""
    return int(os.environ.get("JUNK_EXAMPLES", default))


COMMON = settings(max_examples=examples(60), deadline=None, suppress_health_check=[HealthCheck.too_slow])


@COMMON
@given(data=st.data(), scene=st.sampled_from(BUILTIN_SCENES), mode=st.sampled_from(tuple(Mode)),
       odd_instruction=st.sampled_from(("", "turn off the light", LONG, "$x {y} __import__('os')")) | st.none())
def test_model_junk_gives_an_outcome(data: st.DataObject, scene: str, mode: Mode, odd_instruction: str | None) -> None:
    instruction = instruction_for(scene) if odd_instruction is None else odd_instruction
    run(data, PlanRequest(instruction, scene=scene, mode=mode, execute=True))


@settings(COMMON, max_examples=examples(60))
@given(data=st.data(), scene=st.sampled_from(BUILTIN_SCENES), mode=st.sampled_from(tuple(Mode)),
       filtering=st.sampled_from(tuple(Filtering)), joint=st.booleans())
def test_model_junk_in_the_ablations(data: st.DataObject, scene: str, mode: Mode, filtering: Filtering,
                                     joint: bool) -> None:
    if filtering in (Filtering.GRAPH, Filtering.RELEVANCE):
        joint = True  # the plain pipeline is the test above
    run(data, PlanRequest(instruction_for(scene), scene=scene, mode=mode, execute=True, filtering=filtering,
                          joint_decompose_allocate=joint))


@cache
def allocated(scene: str) -> tuple[Any, ...]:
    """The good answers' subtasks and allocated plans for ``scene``, with its household problem."""
    loaded = load_scene(scene)
    domain = load_domain("household")
    answers = good_answers(scene)
    log = CallLog()
    proposal = prompted.propose(ScriptedModel([answers["propose"]]), log, instruction_for(scene), domain, loaded)
    assert not isinstance(proposal, StageFailure), proposal
    grounded = ground_proposal(proposal, loaded, DEFAULT_TEAM, force_action=True)
    filtered = filter_task(domain, grounded)
    made = prompted.decompose(ScriptedModel([answers["decompose"]]), log, instruction_for(scene), proposal, filtered,
                              grounded.hp)
    assert not isinstance(made, StageFailure), made
    plans = prompted.allocate(ScriptedModel([answers["allocate"]]), log, made[0], made[1], DEFAULT_TEAM, filtered,
                              grounded.hp)
    assert not isinstance(plans, StageFailure), plans
    return made[0], plans, grounded.hp


@settings(COMMON, max_examples=examples(60))
@given(data=st.data(), scene=st.sampled_from(BUILTIN_SCENES))
def test_model_integration_junk_is_a_failure_or_a_checked_schedule(data: st.DataObject, scene: str) -> None:
    subtasks, plans, hp = allocated(scene)
    model = ScriptedModel(lambda request: answer(data, scene, request.schema_name))
    try:
        merged = prompted.integrate(model, CallLog(), subtasks, plans, DEFAULT_TEAM, hp)
    except ModelError as exc:  # only the server's own failure may escape; junk answers are recorded failures
        assert isinstance(exc, ModelUnreachableError) and "scripted: the server timed out" in str(exc), exc
        return
    event("integrate failed" if isinstance(merged, StageFailure) else "integrated")
    if isinstance(merged, StageFailure):
        assert merged.stage is Stage.INTEGRATE and merged.message
        return
    team = {r.name for r in DEFAULT_TEAM}
    assert merged and all(t >= 0 and robot in team and call.skill in SKILLS for t, robot, call in merged)
    assert [(t, robot) for t, robot, _ in merged] == sorted({(t, robot) for t, robot, _ in merged})


#: A server's behaviour, and whether it is the answer's fault (a recorded propose failure) or the server's (ModelError).
HTTP_CASES = {
    "junk text": ([Reply.text("I cannot help with that.")], "failure"),
    "too deep": ([Reply.text("[" * 3000 + "]" * 3000)], "failure"),
    "html page": ([Reply(raw=b"<html><body>502 Bad Gateway</body></html>")], "model error"),
    "server error": ([Reply.failure(500, "internal error")], "model error"),
    "hang": ([Reply.hang(5.0)], "model error"),
}


@pytest.mark.parametrize("case", sorted(HTTP_CASES))
def test_bad_server_gives_a_stage_failure_or_a_model_error(case: str) -> None:
    replies, expected = HTTP_CASES[case]
    with ChatServer(replies * 8) as server:
        model = make_model("openai:test-model", base_url=server.url, timeout_s=3.0, max_retries=1, backoff_s=0.0,
                           no_cache=True, env={"SCALEPLAN_API_KEY": "sk-test"})
        request = PlanRequest(instruction_for("kitchen"), scene="kitchen", execute=True)
        try:
            outcome, _ = plan_instruction(request, model=model)
        except ModelError as exc:
            assert expected == "model error", exc
            assert str(exc).strip()
            return
    assert expected == "failure", outcome
    assert outcome.failure is not None and outcome.failure.stage is Stage.PROPOSE, outcome.failure
    assert "still wrong after repair" in outcome.failure.message


@pytest.mark.parametrize("text", ["[" * 5000 + "]" * 5000, "Here: " + '{"a": ' * 40 + "1" + "}" * 40, "[" * 50000])
def test_deeply_nested_answer_is_not_json(text: str) -> None:
    with pytest.raises(NoJSONError, match="nests more than"):
        extract_json(text)
