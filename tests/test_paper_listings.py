"""The paper's Fig. 2 domain and Fig. 3 problem, as printed: parsed, graphed and filtered, by hand and from the CLI.

Hand computation. Fig. 2 has one action, ``pick(?r - robot ?o - object ?l - location)`` with precondition
``(at ?r ?l) (at-obj ?o ?l)`` and effect ``(holding ?r ?o) (not (at-obj ?o ?l))``. No action changes ``at``
(static), and no action adds ``at-obj`` (only ``pick`` deletes it), so neither precondition can be made true
by an action: ``PRE(pick) = {}``. ``EFF(pick) = {holding(robot, object), ¬at-obj(object, location)}``. One
node, no edges (no self-loops). The backward DFS from ``pick`` keeps ``pick``: ``A_fil = {pick}``, 1/1.

Fig. 3 has r1, obj1, locA, locB. The terminal action ``pick(?, obj1, locA)`` binds obj1 and locA; the open
robot takes every robot the static ``(at ?r loca)`` allows: r1. locB appears in no kept action:
``O_fil = {loca, obj1, r1}``, 3/4. The filtered problem's only plan is ``(pick r1 obj1 loca)``.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from scaleplan.graph.action_graph import action_graph
from scaleplan.graph.filtering import FILTER_MODES, filter_problem
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import ROOT_TYPE
from scaleplan.pddl.parse import read_domain, read_problem
from scaleplan.planners.registry import PLANNERS, PlanStatus

PAPER = Path(__file__).parent / "fixtures" / "pddl" / "paper"
DOMAIN_FILE = PAPER / "fig2-domain.pddl"
PROBLEM_FILE = PAPER / "fig3-problem.pddl"


def _cli(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "scaleplan.cli.main", *argv], capture_output=True, text=True,
                          timeout=120, check=False)


def test_fig2_declares_the_root_type_and_parses() -> None:
    domain = read_domain(DOMAIN_FILE)
    assert dict(domain.types) == {"robot": ROOT_TYPE, "location": ROOT_TYPE}
    pick = domain.action("pick")
    assert [(p.name, p.type) for p in pick.parameters] == [("?r", "robot"), ("?o", ROOT_TYPE), ("?l", "location")]
    problem = read_problem(PROBLEM_FILE, domain)
    assert {o.name: o.type for o in problem.objects} == {"r1": "robot", "obj1": ROOT_TYPE, "loca": "location",
                                                         "locb": "location"}


def test_fig2_graph_by_hand() -> None:
    graph = action_graph(read_domain(DOMAIN_FILE))
    assert graph.nodes == ("pick",)
    assert graph.pre == ((),)
    assert [str(s) for s in graph.eff[0]] == ["¬at-obj(object, location)", "holding(robot, object)"]
    assert graph.static_predicates == ("at",)
    assert graph.edges == ()
    assert graph.backward_order(("pick",)) == ("pick",)


@pytest.mark.parametrize("mode", FILTER_MODES)
def test_fig3_filter_by_hand(mode: str) -> None:
    domain = read_domain(DOMAIN_FILE)
    problem = read_problem(PROBLEM_FILE, domain)
    for terminal in ([GroundAction("pick", ("?", "obj1", "loca"))], []):  # the terminal action, or the goal alone
        f = filter_problem(domain, problem, terminal, mode=mode)
        assert f.kept_actions == ("pick",)
        assert f.relevant_objects == ("loca", "obj1", "r1")
        assert (f.action_ratio, f.object_ratio) == (1.0, 0.75)
        result = PLANNERS["builtin"].solve(f.domain, f.problem, timeout=30)
        assert result.status is PlanStatus.SOLVED
        assert [str(a) for a in result.plan] == ["(pick r1 obj1 loca)"]


def test_fig2_graph_from_the_cli() -> None:
    done = _cli("graph", "--domain", str(DOMAIN_FILE), "--format", "json")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    eff = ["¬at-obj(object, location)", "holding(robot, object)"]
    assert data["nodes"] == [{"name": "pick", "pre": [], "eff": eff}]
    assert data["strict_edges"] == [] and data["relaxed_edges"] == []
    done = _cli("graph", "--domain", str(DOMAIN_FILE), "--goal-actions", "pick")
    assert done.returncode == 0, done.stderr
    assert "backward DFS from pick (strict edges first): pick\n" in done.stdout


@pytest.mark.parametrize("mode", FILTER_MODES)
def test_fig3_filter_from_the_cli(mode: str, tmp_path: Path) -> None:
    done = _cli("filter", "--domain", str(DOMAIN_FILE), "--problem", str(PROBLEM_FILE),
                "--goal-actions", "pick(?, obj1, locA)", "--mode", mode, "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    assert f"A_fil ({mode}) 1/1 actions (100.0%): pick" in done.stdout
    assert f"O_fil ({mode}) 3/4 objects (75.0%):\n  loca\n  obj1\n  r1\n" in done.stdout
    solved = _cli("solve", "--domain", str(tmp_path / "domain.pddl"), "--problem", str(tmp_path / "problem.pddl"))
    assert solved.returncode == 0, solved.stderr
    assert "(pick r1 obj1 loca)" in solved.stdout
    assert "locb" not in (tmp_path / "problem.pddl").read_text()


def test_filter_cli_bad_ground_actions() -> None:
    done = _cli("filter", "--domain", str(DOMAIN_FILE), "--problem", str(PROBLEM_FILE), "--goal-actions", "fly(r1)")
    assert done.returncode == 2 and "not an action of domain simple-pick-place" in done.stderr
    done = _cli("filter", "--domain", str(DOMAIN_FILE), "--problem", str(PROBLEM_FILE), "--goal-actions", "pick(r1)")
    assert done.returncode == 2 and "takes 3 arguments" in done.stderr
    done = _cli("filter", "--domain", str(DOMAIN_FILE), "--scene", "kitchen", "--goal-actions", "pick(r1)")
    assert done.returncode == 2 and "give --problem FILE" in done.stderr
