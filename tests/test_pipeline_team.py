"""The team works side by side wherever only real conflicts allow (issue 11, part 3), and plans stay valid."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console

from scaleplan.bench.datasets import load_tasks
from scaleplan.bench.runner import task_team
from scaleplan.pipeline.outcome import PlanOutcome
from scaleplan.pipeline.report import render_outcome
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.schedule import Step
from scaleplan.world.library import load_scene


def _run(request: PlanRequest) -> PlanOutcome:
    outcome, _ = plan_instruction(request)
    assert outcome.failure is None, outcome.failure
    assert outcome.validation is not None and outcome.validation.valid, outcome.validation
    assert outcome.score is not None and outcome.score.complete, outcome.score
    assert outcome.schedule is not None
    return outcome


def _step(steps: tuple[Step, ...], skill: str, first_arg: str) -> Step:
    return next(s for s in steps if s.skill == skill and s.args[0].startswith(first_arg))


def test_two_robots_fill_one_open_drawer_side_by_side() -> None:
    outcome = _run(PlanRequest("Put the pencil and the pen in the drawer", scene="bedroom", execute=True))
    assert outcome.schedule is not None
    steps = outcome.schedule.steps
    pencil, pen = _step(steps, "PutObject", "Pencil|"), _step(steps, "PutObject", "Pen|")
    assert pencil.robot != pen.robot
    # two puts into one open drawer do not interfere: the later one's object is fetched while the first goes in
    first, second = sorted((pencil, pen), key=lambda s: s.time)
    assert _step(steps, "PickupObject", second.args[0].split("|")[0] + "|").time <= first.time
    opened, closed = _step(steps, "OpenObject", "Drawer"), _step(steps, "CloseObject", "Drawer")
    assert opened.time < first.time and closed.time > second.time  # opening and closing do interfere
    # opening needs no hand: the robot that puts first does not open the drawer before fetching
    assert opened.robot != first.robot


def test_then_keeps_the_order_of_the_goals_but_not_of_the_fetching() -> None:
    outcome = _run(PlanRequest("Put the apple in the fridge, then put the tomato in the fridge", scene="kitchen",
                               execute=True))
    assert outcome.schedule is not None
    steps = outcome.schedule.steps
    apple, tomato = _step(steps, "PutObject", "Apple"), _step(steps, "PutObject", "Tomato")
    assert apple.time < tomato.time  # "then"
    assert _step(steps, "PickupObject", "Tomato").time <= apple.time  # the tomato is fetched meanwhile
    assert len({s.robot for s in steps}) == 2


def test_a_subtask_no_single_robot_can_finish_goes_to_the_team(data_dir: Path) -> None:
    # mat2r-031: the egg's subtask leaves the plate in the closed, running microwave; putting the tomato on it
    # then needs robot2 (SwitchOff), robot1 (OpenObject) and robot3 (PutObject): no single robot can
    task = next(t for t in load_tasks(data_dir / "benchmarks" / "mat2-thor-r.jsonl").tasks if t.id == "mat2r-031")
    outcome = _run(PlanRequest(task.instruction, scene=load_scene(task.floor_plan), robots=task_team(task),
                               goals=task.goals, execute=True))
    assert outcome.schedule is not None
    steps = outcome.schedule.steps
    put = _step(steps, "PutObject", "Tomato")
    opened = [s.time for s in steps if s.skill == "OpenObject" and s.args[0].startswith("Microwave")]
    assert any(t < put.time for t in opened) and {s.robot for s in steps} >= {"robot1", "robot2", "robot3"}


def test_the_subtask_table_names_the_robots_that_do_its_steps() -> None:
    outcome = _run(PlanRequest("Put the apple in the fridge and switch off the light", scene="kitchen", execute=True))
    console = Console(record=True, width=200)
    render_outcome(console, outcome)
    row = next(line for line in console.export_text().splitlines() if line.startswith("│ s1 "))
    doing = {robot for _, robot, subtask in outcome.step_subtasks if subtask == "s1"}
    assert len(doing) > 1 and all(robot in row for robot in doing)  # a second robot opens the fridge for it
