"""Fast Downward through the up-fast-downward driver: exit codes, timeouts, plan files (few calls: each ~0.1-1 s)."""

from __future__ import annotations

import pytest

from planning_cases import BLOCKS, BLOCKS_TOWER5, case
from scaleplan.pddl.ground import GroundAction
from scaleplan.planners import fast_downward
from scaleplan.planners.fast_downward import FastDownwardPlanner, parse_sas_plan, run_fast_downward
from scaleplan.planners.registry import PlanStatus

needs_fd = pytest.mark.skipif(fast_downward.driver_path() is None, reason="up-fast-downward is not installed")


@needs_fd
def test_timeout_kills_and_reports() -> None:
    result = run_fast_downward(BLOCKS, BLOCKS_TOWER5, driver_options=("--alias", "lama-first"), timeout=0.01)
    assert result.status is PlanStatus.TIMEOUT
    assert "0.01 s" in result.message
    assert result.plan == ()


@needs_fd
def test_translate_error_is_an_error_result() -> None:
    broken_problem = "(define (problem p) (:domain blocks) (:objects a - block) (:init (on a)) (:goal (and (on a a))))"
    result = run_fast_downward(BLOCKS, broken_problem, driver_options=("--alias", "lama-first"), timeout=30)
    assert result.status is PlanStatus.ERROR
    assert result.message.startswith("translator rejected the input (exit 31)")
    assert "arity 2 used with 1 arguments" in result.message


@needs_fd
def test_lmcut_plan_is_optimal() -> None:
    task = case("sussman")
    result = FastDownwardPlanner(search_options=("--search", "astar(lmcut())")).solve(task.domain, task.problem)
    assert result.status is PlanStatus.SOLVED
    assert [str(a) for a in result.plan] == [
        "(unstack c a)", "(put-down c)", "(pick-up b)", "(stack b c)", "(pick-up a)", "(stack a b)"
    ]


def test_missing_driver_is_reported(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fast_downward, "driver_path", lambda: None)
    result = run_fast_downward(BLOCKS, BLOCKS_TOWER5, timeout=5)
    assert result.status is PlanStatus.ERROR
    assert "pip install up-fast-downward" in result.message


def test_sas_plan_parsing() -> None:
    text = "(pick-up a)\n(stack a b)\n; cost = 2 (unit cost)\n"
    assert parse_sas_plan(text) == (GroundAction("pick-up", ("a",)), GroundAction("stack", ("a", "b")))
    assert parse_sas_plan("; cost = 0 (unit cost)\n") == ()
    with pytest.raises(ValueError):
        parse_sas_plan("pick-up a\n")
