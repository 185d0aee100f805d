"""A pipeline outcome for people (rich tables) and for programs (JSON, files in ``--out``)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rich.console import Console
from rich.table import Table

from scaleplan.errors import InputError
from scaleplan.files import write_files
from scaleplan.pipeline.outcome import PlanOutcome
from scaleplan.printable import MAX_MESSAGE_CHARS as LONG
from scaleplan.printable import markup_safe

if TYPE_CHECKING:
    from scaleplan.sim.executor import ExecutionResult


def outcome_json(outcome: PlanOutcome) -> dict[str, Any]:
    """Everything a script needs from an outcome, as JSON-serialisable values (deterministic order)."""
    proposal = outcome.proposal
    filtered = outcome.filtered
    data: dict[str, Any] = {
        "instruction": outcome.instruction,
        "scene": outcome.scene,
        "mode": outcome.mode.value,
        "ok": outcome.ok,
        "failure": None if outcome.failure is None else {
            "stage": outcome.failure.stage.value, "message": outcome.failure.message,
            "reason": outcome.failure.reason.value if outcome.failure.reason is not None else None},
        "goals": [str(g) for g in proposal.goals] if proposal else [],
        "terminal_actions": [str(a) for a in proposal.terminal_actions] if proposal else [],
        "not_understood": list(proposal.ungrounded) if proposal else [],
        "beyond_the_simulator": list(proposal.beyond_the_simulator) if proposal else [],
        "understanding": "partial" if proposal is not None and proposal.partial else "full",
        "questions": list(proposal.questions) if proposal else [],
        "confidence": proposal.confidence if proposal else None,
        "filtered": None if filtered is None else {
            "actions": list(filtered.kept_actions), "objects": list(filtered.relevant_objects),
            "action_ratio": round(filtered.action_ratio, 4), "object_ratio": round(filtered.object_ratio, 4),
            "full_actions": filtered.full_action_count, "full_objects": filtered.full_object_count},
        "subtasks": [{"id": s.id, "description": s.description, "goal": [str(g) for g in s.goal],
                      "depends_on": list(s.depends_on)} for s in outcome.subtasks],
        "allocation": None if outcome.allocation is None else {
            "assignment": {k: list(v.robots) for k, v in sorted(outcome.allocation.assignment.items())},
            "makespan_estimate": outcome.allocation.makespan, "exact": outcome.allocation.exact,
            "lower_bound": outcome.allocation.lower_bound, "gap": round(outcome.allocation.gap, 4)},
        "validation": None if outcome.validation is None else {
            "valid": outcome.validation.valid, "message": outcome.validation.message},
        "repairs": [{"subtask": r.subtask, "failure": r.failure, "inserted": [str(a) for a in r.inserted],
                     "removed": [str(a) for a in r.removed]} for r in outcome.repairs],
        "tidy": None if outcome.tidy is None else {"done": list(outcome.tidy.done), "left": list(outcome.tidy.left)},
        "schedule": [] if outcome.schedule is None else [
            {"time": s.time, "robot": s.robot, "skill": s.skill, "args": list(s.args), "call": outcome.call_of(s)}
            for s in outcome.schedule.steps],
        "makespan": None if outcome.schedule is None else outcome.schedule.makespan,
        "seconds": {k: round(v, 4) for k, v in sorted(outcome.seconds.items())},
        "model_seconds": round(outcome.model_seconds, 4),
        "notes": list(outcome.notes),
    }
    if outcome.execution is not None:
        data["execution"] = {
            "executability": round(outcome.execution.executability, 4),
            "attempted": outcome.execution.attempted,
            "succeeded": outcome.execution.succeeded,
            "failures": [{"step": str(r.step), "error": r.error} for r in outcome.execution.failures],
            "repairs": [{"failure": r.failure, "stopped": list(r.stopped), "set_aside": list(r.set_aside),
                         "result": r.result, "replanned_steps": r.replanned_steps}
                        for r in outcome.execution_repairs],
        }
    if outcome.score is not None:
        data["score"] = {"gcr": round(outcome.score.gcr, 4), "complete": outcome.score.complete,
                         "unmet": [str(g) for g in outcome.score.unmet]}
    return data


def render_outcome(console: Console, outcome: PlanOutcome) -> None:
    """The outcome as a person reads it: goals, filtering, subtasks, timeline, repairs, execution.

    Everything that came from the user, a file or a model is escaped (:mod:`scaleplan.printable`).
    """
    m = markup_safe
    proposal = outcome.proposal
    console.print(f"[bold]{m(outcome.instruction)}[/bold]  [dim]scene {m(outcome.scene)}, "
                  f"mode {outcome.mode.value}[/dim]")
    if proposal is not None:
        console.print("goals: " + (m("; ".join(str(g) for g in proposal.goals), LONG) or "none"))
        console.print("terminal actions: " + (m(", ".join(str(a) for a in proposal.terminal_actions), LONG)
                                              or "none"))
        if proposal.ungrounded:
            console.print(f"[yellow]not understood: {m(', '.join(proposal.ungrounded))} - only the rest is planned"
                          "[/yellow]")
        for part in proposal.beyond_the_simulator:
            console.print(f"[yellow]{m(part)}[/yellow]")
        for question in proposal.questions:
            console.print(f"[yellow]question: {m(question)}[/yellow]")
    for note in outcome.notes:
        console.print(f"[dim]note: {m(note)}[/dim]")
    if outcome.filtered is not None:
        f = outcome.filtered
        console.print(f"filtered ({f.mode}): {len(f.kept_actions)}/{f.full_action_count} actions, "
                      f"{len(f.relevant_objects)}/{f.full_object_count} objects")
        console.print("  actions: " + m(", ".join(f.kept_actions), LONG), style="dim")
        console.print("  objects: " + m(", ".join(f.relevant_objects), LONG), style="dim")
    if outcome.subtasks:
        table = Table(title="subtasks")
        for column in ("id", "subtask", "after", "robots"):
            table.add_column(column)
        assignment = outcome.allocation.assignment if outcome.allocation else {}
        doing: dict[str, set[str]] = {}  # who does its steps: integration may hand an OpenObject to another robot
        for _, robot, subtask in outcome.step_subtasks:
            doing.setdefault(subtask, set()).add(robot)
        for s in outcome.subtasks:
            robots = sorted(doing[s.id]) if s.id in doing else assignment[s.id].robots if s.id in assignment else ()
            who = ", ".join(robots) or "-"
            table.add_row(m(s.id), m(s.description), m(", ".join(s.depends_on) or "-"), m(who))
        console.print(table)
    if outcome.schedule is not None and outcome.schedule.steps:
        robots = outcome.schedule.robots
        timeline = Table(title=f"schedule (makespan {outcome.schedule.makespan})")
        timeline.add_column("t", justify="right")
        for robot in robots:
            timeline.add_column(m(robot))
        for t in range(outcome.schedule.makespan):
            cells = {s.robot: m(outcome.call_of(s)) for s in outcome.schedule.at(t)}
            timeline.add_row(str(t), *(cells.get(r, "") for r in robots))
        console.print(timeline)
    for fix in outcome.repairs:
        console.print(f"[cyan]repaired {m(fix.subtask)}[/cyan]: {m(fix.failure)}")
        if fix.inserted:
            console.print("  inserted: " + m(", ".join(str(a) for a in fix.inserted), LONG), style="dim")
        if fix.removed:
            console.print("  removed: " + m(", ".join(str(a) for a in fix.removed), LONG), style="dim")
    if outcome.tidy is not None and (outcome.tidy.done or outcome.tidy.left):
        done = m("; ".join(outcome.tidy.done), LONG) or "nothing"
        console.print(f"tidy-up: {done}")
        for left in outcome.tidy.left:
            console.print(f"  [yellow]not tidied: {m(left)}[/yellow]")
    if outcome.validation is not None:
        style = "green" if outcome.validation.valid else "red"
        console.print(f"[{style}]validation: {m(outcome.validation.message)}[/{style}]")
    if outcome.execution is not None:
        e = outcome.execution
        console.print(f"executed: {e.succeeded}/{e.attempted} skills succeeded (ER {e.executability:.2f})")
        for record in e.failures:
            console.print(f"  [red]{m(record.step)}: {m(record.error)}[/red]")
        for again in outcome.execution_repairs:
            stopped = f"; {', '.join(again.stopped)} stopped responding and was left out" if again.stopped else ""
            console.print(f"[cyan]execution repair[/cyan]: {m(again.failure)}{m(stopped)}; {m(again.result)}")
    if outcome.score is not None:
        score = outcome.score
        verdict = "[green]all goals met[/green]" if score.complete else "[red]goals unmet[/red]"
        if score.complete and proposal is not None and proposal.partial:
            why = "was not understood" if proposal.ungrounded else "cannot be done in AI2-THOR"
            verdict = f"[yellow]the understood goals are met, but part of the instruction {why}[/yellow]"
        unmet = f"; unmet: {m('; '.join(str(g) for g in score.unmet), LONG)}" if score.unmet else ""
        console.print(f"{verdict}: GCR {score.gcr:.2f}{unmet}")
    if outcome.failure is not None:
        console.print(f"[red]failed at {outcome.failure.stage.value}: {m(outcome.failure.message, LONG)}[/red]")
    times = ", ".join(f"{k} {v * 1000:.0f} ms" for k, v in outcome.seconds.items())
    console.print(f"[dim]time: {times}; model {outcome.model_seconds:.2f} s[/dim]")


def trace_jsonl(execution: ExecutionResult) -> str:
    """The execution trace, one attempted skill a line: step, success, error, primitives sent, objects used,
    where the robot stood after it and the state of the objects it used after its time index."""
    lines = []
    for record in execution.records:
        step = record.step
        entry: dict[str, Any] = {
            "time": step.time,
            "robot": step.robot,
            "skill": step.skill,
            "args": list(step.args),
            "success": record.success,
            "error": record.error,
            "primitives": list(record.primitives),
            "object_ids": list(record.object_ids),
            "robot_position": None if record.robot_position is None else list(record.robot_position),
            "state_after": {oid: {k: list(v) if isinstance(v, tuple) else v for k, v in fields}
                            for oid, fields in record.state_after},
        }
        lines.append(json.dumps(entry, sort_keys=True))
    return "".join(line + "\n" for line in lines)


def output_files(outcome: PlanOutcome) -> dict[str, str]:
    """Every file of ``--out`` by name: the run's artefacts, ``trace.jsonl`` if it ran, ``report.html``."""
    from scaleplan.pages.plan_page import plan_page

    files = dict(outcome.artefacts)
    if outcome.execution is not None:
        files["trace.jsonl"] = trace_jsonl(outcome.execution)
    files["report.html"] = plan_page(outcome)
    return files


def write_outputs(directory: Path, outcome: PlanOutcome) -> tuple[str, ...]:
    """Write :func:`output_files` into ``directory``; returns the names written."""
    files = output_files(outcome)
    try:
        write_files(directory, files)  # all or nothing: a failure never leaves half a set
    except OSError as exc:
        raise InputError(f"cannot write the outputs to {directory}: {exc}") from None
    return tuple(sorted(files))
