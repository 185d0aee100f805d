"""Benchmark reports: Tables II-IV, clutter and failure tables from stored rows; the report command's files."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from scaleplan.bench.jobs import Cause, JobKey, JobResult, JobStatus
from scaleplan.bench.report import NEEDS_MODEL, build_tables
from scaleplan.bench.results import failure_cause
from scaleplan.bench.store import RESULTS_FILE, ResultStore
from scaleplan.cli.main import main
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Stage, StageFailure
from scaleplan.scoring.metrics import TaskScore
from scaleplan.task import GoalEntry


def _job(task: str, method: str, category: str, *, complete: bool, clutter: int = 0, status: JobStatus = JobStatus.RAN,
         cause: Cause = Cause.NONE, planning: float = 1.0) -> JobResult:
    return JobResult(
        JobKey(task, method, 0, clutter, "offline"), status, category=category, complete=complete,
        gcr=1.0 if complete else 0.5, er=1.0 if complete else 0.5, goals=2,
        unmet=() if complete else ("Fridge contains Apple",), cause=Cause.NONE if complete else cause,
        first_failure="" if complete else "t=1 robot1: PutObject(Apple|1, Fridge|1): Target openable Receptacle is "
                                          "CLOSED", planning_seconds=planning, compute_seconds=planning,
        object_ratio=0.1 if method == "scale-plan" else 1.0, action_ratio=0.2, makespan=3, robots_used=2,
    )


JOBS = [
    _job("t1", "scale-plan", "simple", complete=True),
    _job("t2", "scale-plan", "simple", complete=False, cause=Cause.MISSING_PRECONDITION),
    _job("t3", "scale-plan", "complex", complete=True),
    _job("t1", "scale-plan", "simple", complete=True, clutter=100, planning=1.5),
    _job("t2", "scale-plan", "simple", complete=True, clutter=100, planning=1.5),
    _job("t3", "scale-plan", "complex", complete=False, clutter=100, cause=Cause.GROUNDING, planning=1.5),
    _job("t1", "no-ef", "simple", complete=False, cause=Cause.EXECUTION, planning=4.0),
    _job("t1", "llm+p", "simple", complete=False, status=JobStatus.NEEDS_MODEL),
]


def _table(name: str) -> list[tuple[str, ...]]:
    (table,) = [t for t in build_tables(JOBS) if t.name == name]
    return list(table.rows)


def test_table_ii_in_the_papers_layout_with_every_published_row() -> None:
    table = next(t for t in build_tables(JOBS) if t.name == "table2")
    assert table.columns[2:6] == ("Simple No. Tasks", "Simple TCR", "Simple GCR", "Simple ER")
    assert table.columns[-3:] == ("Overall TCR", "Overall GCR", "Overall ER")
    rows = {(r[0], r[1]): r for r in table.rows}
    ours = rows[("scale-plan", "offline")]
    assert ours[2:6] == ("2", "50.0", "75.0", "75.0") and ours[-3] == "66.7"
    assert rows[("llm+p", "offline")][3] == NEEDS_MODEL
    # the paper's Table II in full: every method, every category, after our run of the same method
    paper = {r[0]: r for r in table.rows if r[1] == "GPT-5.2 (paper)"}
    assert list(paper) == ["LLM as a Planner", "LLM+P (PDDL based)", "LaMMA-P (PDDL plan only)",
                           "LaMMA-P (LLM corrected)", "Scale Plan (Ours)"]
    assert paper["Scale Plan (Ours)"][2:] == ("25", "92", "95", "98", "17", "59", "75", "92", "7", "71", "71", "82",
                                              "78", "85", "94")
    assert paper["LLM+P (PDDL based)"][-3:] == ("39", "50", "67")
    names = [r[0] for r in table.rows]
    assert names.index("scale-plan") + 1 == names.index("Scale Plan (Ours)")
    assert ("no-ef", "offline") not in rows  # ablations are Table III


def test_table_iii_per_category_and_iv_and_clutter() -> None:
    table3 = next(t for t in build_tables(JOBS) if t.name == "table3")
    ablations = {r[0]: r for r in table3.rows}
    assert ablations["no-ef"][2:4] == ("1", "0.0") and ablations["no-ef"][-2] == "1.000"
    assert ablations["scale-plan"][-2] == "0.100"
    assert ablations["No-EF + Joint Task Planning (JTP)"][2:6] == ("25", "80", "85", "96")
    assert ablations["LLM-Based Shallow Filtering (LLM-SF)"][10:14] == ("7", "57", "64", "85")
    assert ablations["ScalePlan (Full Model)"][-5:-2] == ("78", "85", "94")
    timing = {r[0]: r for r in next(t for t in build_tables(JOBS) if t.name == "table4").rows}
    assert timing["no-ef"][2] == "4.000" and timing["no-ef"][-1] == "4.000"
    assert timing["LaMMA-P (LLM corrected)"][2:] == ("57", "67.6", "83", "64.39")
    detail = {(r[0], r[2]): r for r in _table("table4-detail")}
    assert detail[("no-ef", "overall")][4] == "4.000"
    assert ("llm+p", "overall") not in detail
    clutter = {(r[0], r[2]): r for r in _table("clutter")}
    assert clutter[("scale-plan", "0")][4] == "66.7" and clutter[("scale-plan", "100")][5] == "1.500"


def test_failures_grouped_by_cause_in_a_fixed_order() -> None:
    rows = _table("failures")
    assert [r[0] for r in rows] == ["grounding", "missing-precondition", "execution"]
    assert rows[1][1:3] == ("t2", "scale-plan") and "CLOSED" in rows[1][7] and rows[1][6] == "Fridge contains Apple"


def test_report_command_prints_and_writes_markdown_and_csv(tmp_path: Path,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    with ResultStore(tmp_path / RESULTS_FILE) as store:
        for job in JOBS:
            store.add(job)
    assert main(["report", str(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert "Table II" in printed and "Failure analysis" in printed
    markdown = (tmp_path / "report.md").read_text()
    assert "### Table III" in markdown and "| scale-plan | offline | 2 | 50.0 | 75.0 | 75.0 |" in markdown
    assert "Scale-Plan: Scalable Language-Enabled Task Planning" in markdown  # the citation
    table2 = list(csv.reader(io.StringIO((tmp_path / "table2.csv").read_text())))
    assert table2[0][:4] == ["Method", "LLM", "Simple No. Tasks", "Simple TCR"]
    assert {p.name for p in tmp_path.glob("*.csv")} == {"table2.csv", "table3.csv", "table4.csv",
                                                        "table4-detail.csv", "clutter.csv", "failures.csv"}
    assert main(["report", str(tmp_path / "missing")]) == 2
    assert "no results.sqlite" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("stage", "message", "cause"),
    [
        (Stage.PROPOSE, "no goal could be read", Cause.GROUNDING),
        (Stage.FILTER, "unknown object Pensil", Cause.GROUNDING),
        (Stage.ALLOCATE, "no coalition", Cause.ALLOCATION),
        (Stage.DECOMPOSE, "no robot or pair of robots can do s1 (PickupObject(Sofa)): too heavy", Cause.ALLOCATION),
        (Stage.DECOMPOSE, "no robot or pair of robots can do s1: no action can make (cooked bread_1) true",
         Cause.MISSING_PRECONDITION),
        (Stage.PLAN, "fd-lmcut found no plan", Cause.MISSING_PRECONDITION),
        (Stage.EXECUTE, "Target openable Receptacle is CLOSED, can't place if target is not open!",
         Cause.MISSING_PRECONDITION),
        (Stage.EXECUTE, "Object ID appears to be invalid.", Cause.EXECUTION),
        (Stage.INTEGRATE, "s1 (CleanObject(Lettuce)): search did not finish before the deadline (30 s)", Cause.TIMEOUT),
    ],
)
def test_failure_cause_of_a_stage_failure(stage: Stage, message: str, cause: Cause) -> None:
    outcome = PlanOutcome("do it", "kitchen", Mode.VERIFIED, failure=StageFailure(stage, message))
    assert failure_cause(outcome, None, None) is cause


def test_a_clean_run_that_misses_goals_is_grounding_and_a_complete_one_has_no_cause() -> None:
    outcome = PlanOutcome("do it", "kitchen", Mode.VERIFIED)
    missed = TaskScore((False,), 0.0, False, (GoalEntry("Fridge", ("Apple",)),))
    assert failure_cause(outcome, missed, None) is Cause.GROUNDING
    assert failure_cause(outcome, TaskScore((True,), 1.0, True, ()), None) is Cause.NONE


def test_paper_numbers_only_beside_mat2_thor_results(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for table in build_tables(JOBS, paper=False)[:3]:
        assert all(row[1] == "offline" for row in table.rows)  # no paper rows
        assert not any(c.startswith("Vague") for c in table.columns)  # nor the paper's categories
    with ResultStore(tmp_path / RESULTS_FILE) as store:
        store.add(JOBS[0])
        store.set_meta("task_files", '["mat-thor.jsonl"]')
    assert main(["report", str(tmp_path), "--no-write"]) == 0
    assert "the paper's rows are left out" in capsys.readouterr().out
