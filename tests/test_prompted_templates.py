"""Every prompt template renders with a real filtered problem, and its schema accepts a hand-written good answer
and rejects a bad one (parametrised over every template file shipped)."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest

from prompted_cases import INSTRUCTION, TEAM, allocated, decomposed, good, kitchen_world
from scaleplan.llm import validate
from scaleplan.pddl.write import domain_to_pddl
from scaleplan.pipeline.outcome import Proposal
from scaleplan.pipeline.prompted import templates
from scaleplan.pipeline.prompted.allocate import allocate_values
from scaleplan.pipeline.prompted.decompose import decompose_values
from scaleplan.pipeline.prompted.propose import propose_request_values, to_proposal
from scaleplan.pipeline.prompted.render import (
    filtered_objects,
    goal_predicates_text,
    objects_text,
    skills_of,
    skills_text,
    subtasks_text,
    team_text,
)
from scaleplan.pipeline.prompted.shallow_filter import shallow_filter_values

PROMPTS = Path(templates.__file__).resolve().parent.parent / "prompts"
FILES = sorted(p.name for p in PROMPTS.glob("*.txt"))

GOAL = {"goal": ["(in apple_1 fridge_1)", "(not (toggled lightswitch_1))"]}
SCHEDULE = good("integrate")

#: template -> (a hand-written good answer, a bad one the schema must reject)
ANSWERS: dict[str, tuple[Any, Any]] = {
    "propose": (good("propose"), {"terminal_actions": [{"skill": "PutObject", "args": []}], "goals": []}),
    "shallow_filter": (good("shallow_filter"), {"objects": "apple_1"}),
    "decompose": (good("decompose"), {"subtasks": [{"id": "s1", "steps": [{"skill": "GoToObject"}]}]}),
    "decompose_allocate": (good("decompose_allocate"), good("decompose")),  # robots missing
    "allocate": (good("allocate"), {"allocations": [{"subtask": "s1", "robots": []}]}),
    "integrate": (SCHEDULE, {"schedule": [{"time": -1, "robot": "robot1", "skill": "GoToObject", "args": ["Apple"]}]}),
    "llm_as_planner": (SCHEDULE, {"schedule": [{"time": 0, "robot": "robot1", "skill": "GoToObject"}]}),
    "correct_plan": (SCHEDULE, {"schedule": []}),
    "pddl_goal": (GOAL, {"goal": []}),
    "pddl_problem": ({"problem": "(define (problem p) (:domain household) (:objects) (:init) (:goal (and)))"},
                     {"problem": ["(define (problem p))"]}),
    "subtask_problem": ({"problem": "(define (problem s1) (:domain household) (:objects) (:init) (:goal (and)))"},
                        {"goal": ["(in apple_1 fridge_1)"]}),
    "combine_plans": (SCHEDULE, {"schedule": [{"time": 0, "robot": "robot1", "skill": "GoToObject", "args": []}]}),
}


def values_for(name: str, version: int | None = None) -> dict[str, str]:
    """The inputs each stage really renders its template with, from the filtered kitchen problem."""
    w = kitchen_world()
    proposal: Proposal = to_proposal(good("propose"), w.scene)
    objects = objects_text(w.hp, filtered_objects(w.filtered, w.hp), w.filtered.problem)
    if name == "propose":
        return propose_request_values(INSTRUCTION, w.domain, w.scene)
    if name == "shallow_filter":
        return shallow_filter_values(INSTRUCTION, proposal, w.hp)
    if name == "decompose":
        return decompose_values(INSTRUCTION, proposal, w.filtered, w.hp)
    if name == "decompose_allocate":
        return decompose_values(INSTRUCTION, proposal, w.filtered, w.hp) | {"team": team_text(TEAM)}
    subtasks, plans = decomposed()
    if name == "allocate":
        return allocate_values(subtasks, plans, TEAM, w.filtered, w.hp)
    _, allocated_plans = allocated()
    skills = skills_text(skills_of(w.domain))
    if name == "integrate":
        return {"subtasks": subtasks_text(subtasks, allocated_plans), "team": team_text(TEAM)}
    if name == "llm_as_planner":
        values = {"instruction": INSTRUCTION, "skills": skills, "objects": objects, "team": team_text(TEAM)}
        return values if version == 1 else values | {"domain": domain_to_pddl(w.domain)}
    if name in ("pddl_problem", "subtask_problem"):
        values = {"instruction": INSTRUCTION, "domain": domain_to_pddl(w.domain), "scene": objects,
                  "team": team_text(TEAM)}
        if name == "subtask_problem":
            del values["team"]
            values |= {"subtask": "s1: put the apple in the fridge", "robots": team_text(TEAM[:1])}
        return values
    if name == "combine_plans":
        return {"instruction": INSTRUCTION, "subplans": subtasks_text(subtasks, allocated_plans),
                "team": team_text(TEAM)}
    if name == "correct_plan":
        return {"instruction": INSTRUCTION, "plan": "t=0 robot1: GoToObject(apple_1)", "skills": skills,
                "objects": objects, "team": team_text(TEAM)}
    if name == "pddl_goal":
        return {"instruction": INSTRUCTION, "predicates": goal_predicates_text(), "objects": objects}
    raise AssertionError(f"no test inputs for template {name}: add them here")


def test_there_are_templates_for_every_stage() -> None:
    names = {re.sub(r"\.v\d+\.txt$", "", f) for f in FILES}
    assert {"propose", "shallow_filter", "decompose", "allocate", "decompose_allocate", "integrate"} <= names
    assert {"llm_as_planner", "pddl_problem", "pddl_goal", "subtask_problem", "combine_plans", "correct_plan"} <= names
    assert set(templates.template_files()) == set(FILES)


@pytest.mark.parametrize("file_name", FILES)
def test_template_renders_with_a_real_filtered_problem(file_name: str) -> None:
    name, version = re.match(r"^(.*)\.v(\d+)\.txt$", file_name).groups()  # type: ignore[union-attr]
    template = templates.load_template(name, int(version))
    assert (PROMPTS / f"{name}.v{version}.schema.json").is_file()
    values = values_for(name, int(version))
    system, user = template.render(**values)
    assert system.strip() and user.strip()
    for value in values.values():
        assert value.strip() in system + user
    assert "$" not in re.sub(r"\$\$", "", system + user)
    assert template.render(**values_for(name, int(version))) == (system, user)  # deterministic
    request = template.request(values)
    assert request.schema_name == name


@pytest.mark.parametrize("file_name", FILES)
def test_schema_accepts_a_good_answer_and_rejects_a_bad_one(file_name: str) -> None:
    name = re.sub(r"\.v\d+\.txt$", "", file_name)
    template = templates.load_template(name)
    good_answer, bad_answer = ANSWERS[name]
    assert validate(good_answer, template.schema) == []
    assert validate(bad_answer, template.schema) != []


def test_filtered_objects_are_rendered_sorted_and_only_filtered() -> None:
    w = kitchen_world()
    text = decompose_values(INSTRUCTION, to_proposal(good("propose"), w.scene), w.filtered, w.hp)["objects"]
    names = [line.split()[1] for line in text.splitlines()]
    assert names == sorted(names) and "apple_1" in names and "fridge_1" in names
    assert "bread_1" not in names and "robot1" not in names and not any(n.startswith("kind-") for n in names)


def test_a_template_whose_header_disagrees_with_its_placeholders_is_refused(tmp_path: Path) -> None:
    schema = json.loads((PROMPTS / "propose.v1.schema.json").read_text())
    text = "# template: t\n# version: 1\n# inputs: a\n# schema: t.v1.schema.json\n[system]\nS $a\n[user]\nU $b\n"
    with pytest.raises(ValueError, match="placeholders"):
        templates.parse_template(text, "t.v1.txt", schema)
    with pytest.raises(ValueError, match="header line"):
        templates.parse_template("[system]\nS\n[user]\nU\n", "t.v1.txt", schema)
    good_text = text.replace("$b", "$a and $$5")
    template = templates.parse_template(good_text, "t.v1.txt", schema)
    assert template.render(a="{x} $y") == ("S {x} $y\n", "U {x} $y and $5\n")
    with pytest.raises(ValueError, match="missing inputs"):
        template.render()


def test_a_schema_outside_the_supported_subset_is_refused() -> None:
    text = "# template: t\n# version: 1\n# inputs: a\n# schema: s\n[system]\n$a\n[user]\n$a\n"
    with pytest.raises(ValueError, match="unsupported keyword"):
        templates.parse_template(text, "t.v1.txt", {"type": "object", "oneOf": []})
