"""``report.html`` of one run: what was asked and understood, the schedule as a Gantt chart, the action graph
with the kept schemas, a top-down map of the executed episode, and the goal checklist.

One self-contained file: inline SVG and CSS, no script, no network.

>>> from scaleplan.pipeline.outcome import Mode, PlanOutcome
>>> page_text = plan_page(PlanOutcome("Switch off the light", "kitchen", Mode.VERIFIED))
>>> "Switch off the light" in page_text and page_text.startswith("<!DOCTYPE html>")
True
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from scaleplan.pages.svg import colour, esc, html_table, legend, page, svg, text
from scaleplan.pipeline.outcome import PlanOutcome
from scaleplan.robots import SKILLS
from scaleplan.schedule import Schedule
from scaleplan.sim.executor import ExecutionResult

Point = tuple[float, float, float]


def skill_colour(skill: str) -> str:
    return colour(SKILLS.index(skill)) if skill in SKILLS else "#999999"


def gantt_svg(outcome: PlanOutcome) -> str:
    """One lane per robot, a box per step coloured by skill; hatched gaps are idle time; failed steps outlined
    red with a cross; arrows from a subtask's last step to the first step of each subtask that waits for it."""
    schedule = outcome.schedule or Schedule()
    assignment = outcome.allocation.assignment if outcome.allocation is not None else {}
    robots = sorted({*schedule.robots, *(r for a in assignment.values() for r in a.robots)})
    failed = {r.step: r.error for r in outcome.execution.failures} if outcome.execution is not None else {}
    span = max(schedule.makespan, 1)
    left, lane_h, head = 90.0, 48.0, 56.0
    unit = max(60.0, min(150.0, 900.0 / span))
    width = left + unit * span + 20
    height = head + lane_h * len(robots) + 34
    parts = ['<defs><pattern id="idle" width="8" height="8" patternUnits="userSpaceOnUse" '
             'patternTransform="rotate(45)"><rect width="8" height="8" fill="#f4f4f4"/>'
             '<line x1="0" y1="0" x2="0" y2="8" stroke="#dddddd" stroke-width="3"/></pattern>'
             '<marker id="dep-arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" '
             'orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#444"/></marker></defs>',
             text(8, 18, f"schedule: {len(schedule.steps)} steps, makespan {schedule.makespan}", size=14,
                  weight="bold")]
    skills = list(dict.fromkeys(s.skill for s in schedule.steps))
    key, key_w = legend([(k, skill_colour(k)) for k in skills], 8, 40)
    parts.append(key)
    parts.append(text(8 + key_w + 12, 40, "hatched: idle; red outline ✗: failed in execution; brackets: subtasks; "
                      "arrows: waits for", size=11, css="dim"))
    lane_of = {r: i for i, r in enumerate(robots)}
    for robot, i in lane_of.items():
        y = head + i * lane_h
        parts.append(f'<rect class="idle" x="{left}" y="{y + 4:.1f}" width="{unit * span:.1f}" '
                     f'height="{lane_h - 8:.1f}" fill="url(#idle)"/>')
        parts.append(text(8, y + lane_h / 2 + 4, robot, size=12, weight="bold"))
    for t in range(span + 1):
        x = left + t * unit
        parts.append(f'<line x1="{x:.1f}" x2="{x:.1f}" y1="{head}" y2="{head + lane_h * len(robots)}" '
                     'class="grid"/>')
        if t < span:
            parts.append(text(x + unit / 2, head + lane_h * len(robots) + 16, f"t={t}", anchor="middle", size=10))
    box_h = lane_h - 20
    for step in schedule.steps:
        x, y = left + step.time * unit + 2, head + lane_of[step.robot] * lane_h + 14
        error = failed.get(step)
        outline = ' class="step failed"' if error is not None else ' class="step"'
        tip = f"{step}" + (f" - FAILED: {error}" if error is not None else "")
        parts.append(f'<rect{outline} x="{x:.1f}" y="{y:.1f}" width="{unit - 4:.1f}" height="{box_h:.1f}" '
                     f'rx="4" fill="{skill_colour(step.skill)}"><title>{esc(tip)}</title></rect>')
        label = outcome.call_of(step)
        room = int((unit - 10) / 6)
        parts.append(text(x + 4, y + box_h / 2 + 4, label if len(label) <= room else label[: room - 1] + "…",
                          size=10, css="on-bar"))
        if error is not None:
            parts.append(text(x + unit - 12, y + 12, "✗", anchor="middle", size=14, weight="bold", css="bad"))
    parts.extend(_subtask_labels(outcome, lane_of, left, unit, head, lane_h))
    parts.extend(_dependency_arrows(outcome, lane_of, left, unit, head, lane_h))
    width = max(width, 8 + key_w + 12 + 560)  # room for the legend line
    return svg(width, height, "".join(parts), label="Gantt chart", css_class="gantt")


def _subtask_spans(outcome: PlanOutcome, lane_of: Mapping[str, int]) -> dict[str, tuple[int, int, int]]:
    """Each subtask's first and last schedule time and its lane (its first robot's)."""
    times: dict[str, list[int]] = {}
    lanes: dict[str, list[int]] = {}
    for time, robot, subtask in outcome.step_subtasks:
        if robot in lane_of:
            times.setdefault(subtask, []).append(time)
            lanes.setdefault(subtask, []).append(lane_of[robot])
    return {subtask: (min(ts), max(ts), min(lanes[subtask])) for subtask, ts in times.items()}


def _subtask_labels(outcome: PlanOutcome, lane_of: Mapping[str, int], left: float, unit: float, head: float,
                    lane_h: float) -> list[str]:
    """A bracket over each subtask's span in its lane, with its id, so a lane's subtasks can be told apart."""
    marks = []
    for subtask, (first, last, lane) in sorted(_subtask_spans(outcome, lane_of).items()):
        x1, x2, y = left + first * unit + 3, left + (last + 1) * unit - 3, head + lane * lane_h + 10
        marks.append(f'<path class="subtask-span" d="M{x1:.1f},{y + 2:.1f} V{y:.1f} H{x2:.1f} V{y + 2:.1f}" '
                     f'fill="none" stroke="#666" stroke-width="1"/>')
        marks.append(text(x1 + 2, y - 1, subtask, size=9, css="dim"))
    return marks


def _dependency_arrows(outcome: PlanOutcome, lane_of: Mapping[str, int], left: float, unit: float, head: float,
                       lane_h: float) -> list[str]:
    """An arrow from each subtask's last step to the first step of each subtask that waits for it (one that starts
    right after it in the same lane needs none: the bracket order shows it)."""
    spans = _subtask_spans(outcome, lane_of)
    arrows = []
    for subtask in outcome.subtasks:
        for before in subtask.depends_on:
            if before not in spans or subtask.id not in spans:
                continue
            (_, last, a), (start, _, b) = spans[before], spans[subtask.id]
            end = last + 1
            if a == b and start <= end:
                continue
            x1, x2 = left + end * unit - 2, left + start * unit + 2
            y1, y2 = head + a * lane_h + lane_h / 2 + 4, head + b * lane_h + lane_h / 2 + 4
            if a == b:  # same lane, later: arc below the boxes
                low = head + a * lane_h + lane_h - 2
                shape = (f"M{x1:.1f},{low:.1f} C{x1 + 20:.1f},{low + 8:.1f} {x2 - 20:.1f},{low + 8:.1f} "
                         f"{x2:.1f},{low:.1f}")
            else:
                shape = f"M{x1:.1f},{y1:.1f} C{x1 + 30:.1f},{y1:.1f} {x2 - 30:.1f},{y2:.1f} {x2:.1f},{y2:.1f}"
            arrows.append(f'<path class="dependency" d="{shape}" fill="none" stroke="#444" stroke-width="1.5" '
                          f'marker-end="url(#dep-arrow)"><title>{esc(subtask.id)} waits for {esc(before)}</title>'
                          "</path>")
    return arrows


def _xz(meta: Mapping[str, object]) -> tuple[float, float] | None:
    where = meta.get("position")
    if not isinstance(where, Mapping):
        return None
    x, z = where.get("x"), where.get("z")
    return (float(x), float(z)) if isinstance(x, int | float) and isinstance(z, int | float) else None


def scene_map_svg(execution: ExecutionResult, robots: Sequence[str]) -> str:
    """Top-down (x, z) map of the episode from the simulator's positions: every object a grey dot, the objects the
    plan used labelled, each robot's path from its start through where it stood after each step."""
    objects = [(str(o.get("objectId", "")), str(o.get("objectType", "")), _xz(o)) for o in execution.final_objects]
    placed = [(oid, kind, p) for oid, kind, p in objects if p is not None]
    used = {oid for r in execution.records for oid in r.object_ids}
    paths: dict[str, list[tuple[float, float]]] = {}
    for index, robot in enumerate(robots):
        start = execution.start_positions[index] if index < len(execution.start_positions) else None
        paths[robot] = [(start[0], start[2])] if start is not None else []
    for record in execution.records:
        p = record.robot_position
        if p is not None and record.step.robot in paths and (not paths[record.step.robot]
                                                             or paths[record.step.robot][-1] != (p[0], p[2])):
            paths[record.step.robot].append((p[0], p[2]))
    every = [p for _, _, p in placed] + [q for path in paths.values() for q in path]
    if not every:
        return '<p class="dim">no positions to draw</p>'
    xs, zs = [p[0] for p in every], [p[1] for p in every]
    lo_x, hi_x, lo_z, hi_z = min(xs), max(xs), min(zs), max(zs)
    size, pad, head = 560.0, 30.0, 50.0
    scale = (size - 2 * pad) / max(hi_x - lo_x, hi_z - lo_z, 0.5)

    def at(x: float, z: float) -> tuple[float, float]:
        return pad + (x - lo_x) * scale, head + pad + (hi_z - z) * scale  # north (+z) up

    parts = [text(8, 18, "top-down map (x right, z up, metres): robot paths and the objects the plan used",
                  size=14, weight="bold")]
    key, _ = legend([(r, colour(i)) for i, r in enumerate(robots)], 8, 40)
    parts.append(key)
    for oid, kind, (x, z) in placed:
        if oid in used:
            continue
        px, py = at(x, z)
        parts.append(f'<circle class="object" cx="{px:.1f}" cy="{py:.1f}" r="2.5" fill="#bbbbbb">'
                     f"<title>{esc(kind)} {esc(oid)}</title></circle>")
    for i, robot in enumerate(robots):
        points = [at(x, z) for x, z in paths.get(robot, [])]
        if not points:
            continue
        line = " ".join(f"{x:.1f},{y:.1f}" for x, y in points)
        parts.append(f'<polyline class="path" points="{line}" fill="none" stroke="{colour(i)}" stroke-width="2.5" '
                     f'stroke-opacity="0.8"/>')
        sx, sy = points[0]
        parts.append(f'<rect class="robot-start" x="{sx - 5:.1f}" y="{sy - 5:.1f}" width="10" height="10" '
                     f'fill="{colour(i)}"><title>{esc(robot)} starts here</title></rect>')
    for oid, kind, (x, z) in placed:
        if oid not in used:
            continue
        px, py = at(x, z)
        parts.append(f'<circle class="used-object" cx="{px:.1f}" cy="{py:.1f}" r="6" fill="#ffffff" stroke="#222" '
                     f'stroke-width="2"><title>{esc(oid)}</title></circle>')
        parts.append(text(px + 8, py - 6, kind, size=11, weight="bold"))
    return svg(size + 240, size + head, "".join(parts), label="top-down map", css_class="map")


def _goal_list(outcome: PlanOutcome) -> str:
    goals = outcome.proposal.goals if outcome.proposal is not None else ()
    score = outcome.score
    if score is not None and len(score.satisfied) == len(goals):
        items = [(g, ok) for g, ok in zip(goals, score.satisfied, strict=True)]
    elif score is not None:
        unmet = set(score.unmet)
        items = [(g, g not in unmet) for g in goals]
    else:
        return "<ul class=\"goals\">" + "".join(f"<li>☐ {esc(g)} <span class=\"dim\">(not executed)</span></li>"
                                                 for g in goals) + "</ul>"
    rows = "".join(f'<li class="{"ok" if ok else "bad"}">{"☑" if ok else "☒"} {esc(g)}</li>' for g, ok in items)
    verdict = (f'<p class="{"ok" if score.complete else "bad"}">GCR {score.gcr:.2f}: '
               f'{"all goals met" if score.complete else "goals unmet"}</p>')
    return f'<ul class="goals">{rows}</ul>{verdict}'


def plan_page(outcome: PlanOutcome) -> str:
    """The whole page (see the module docstring)."""
    from scaleplan.domains import load_domain
    from scaleplan.graph.action_graph import action_graph
    from scaleplan.pages.graph_picture import action_graph_svg

    proposal = outcome.proposal
    parts = [f"<h1>{esc(outcome.instruction)}</h1>",
             f'<p class="dim">scene {esc(outcome.scene)}, mode {esc(outcome.mode.value)}</p>']
    if outcome.failure is not None:
        parts.append(f'<p class="bad">failed at {esc(outcome.failure.stage.value)}: {esc(outcome.failure.message)}</p>')
    parts.append("<h2>What was understood</h2>")
    if proposal is not None:
        parts.append(html_table(("goals", "terminal actions", "not understood"), [(
            "; ".join(str(g) for g in proposal.goals) or "none",
            ", ".join(str(a) for a in proposal.terminal_actions) or "none",
            ", ".join(proposal.ungrounded) or "-")]))
    for note in outcome.notes:
        parts.append(f'<p class="dim">note: {esc(note)}</p>')
    if outcome.subtasks:
        assignment = outcome.allocation.assignment if outcome.allocation else {}
        parts.append(html_table(("subtask", "what", "after", "robots"), [
            (s.id, s.description, ", ".join(s.depends_on) or "-",
             ", ".join(assignment[s.id].robots) if s.id in assignment else "-") for s in outcome.subtasks]))
    parts.append("<h2>Schedule</h2>")
    if outcome.schedule is not None and outcome.schedule.steps:
        parts.append(gantt_svg(outcome))
    else:
        parts.append('<p class="dim">no schedule</p>')
    if outcome.validation is not None:
        css = "ok" if outcome.validation.valid else "bad"
        parts.append(f'<p class="{css}">validation: {esc(outcome.validation.message)}</p>')
    for fix in outcome.repairs:
        parts.append(f"<p>repaired {esc(fix.subtask)}: {esc(fix.failure)}</p>")
    if outcome.filtered is not None:
        f = outcome.filtered
        parts.append("<h2>Action graph</h2>")
        parts.append(f"<p>filtering kept {len(f.kept_actions)}/{f.full_action_count} actions and "
                     f"{len(f.relevant_objects)}/{f.full_object_count} objects: {esc(', '.join(f.relevant_objects))}"
                     "</p>")
        parts.append(action_graph_svg(action_graph(load_domain("household")), f.kept_actions))
    parts.append("<h2>Execution</h2>")
    execution = outcome.execution
    if execution is not None:
        parts.append(f"<p>{execution.succeeded}/{execution.attempted} skills succeeded "
                     f"(ER {execution.executability:.2f})</p>")
        for record in execution.failures:
            parts.append(f'<p class="bad">{esc(record.step)}: {esc(record.error)}</p>')
        parts.append(scene_map_svg(execution, _team_order(outcome)))
    else:
        parts.append('<p class="dim">not executed (plan with --execute, or scaleplan execute plan.json)</p>')
    parts.append("<h2>Goals</h2>")
    parts.append(_goal_list(outcome))
    times = ", ".join(f"{k} {v * 1000:.0f} ms" for k, v in outcome.seconds.items())
    parts.append(f'<p class="dim">time: {esc(times)}; model {outcome.model_seconds:.2f} s</p>')
    return page(f"scaleplan: {outcome.instruction}", "\n".join(parts))


def _team_order(outcome: PlanOutcome) -> list[str]:
    """Robots in team order (agent i is robot i), as plan.json lists them."""
    import json

    document = outcome.artefacts.get("plan.json")
    if document:
        return [str(r["name"]) for r in json.loads(document).get("robots", [])]
    return list(outcome.schedule.robots) if outcome.schedule else []
