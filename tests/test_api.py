"""The Python API: `import scaleplan` is cheap, the names in __all__ exist, the README's example runs."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

import scaleplan
from conftest import REPO


def test_every_name_in_all_resolves_and_is_documented() -> None:
    for name in scaleplan.__all__:
        value = getattr(scaleplan, name)
        if callable(value) and not isinstance(value, type) and name != "Team":
            assert value.__doc__, f"scaleplan.{name} has no docstring"
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        _ = scaleplan.nope  # type: ignore[attr-defined]


def test_import_scaleplan_loads_neither_the_pipeline_nor_openai() -> None:
    probe = "import sys, scaleplan; print(sorted(m for m in sys.modules if m.startswith(('scaleplan.', 'openai'))))"
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert json.loads(done.stdout.replace("'", '"')) == []


def test_plan_outcome_write_keeps_every_file(tmp_path: Path) -> None:
    outcome = scaleplan.plan("Put the apple in the fridge and switch off the light", execute=True)
    written = outcome.write(tmp_path / "run")
    assert {"plan.json", "plan.py", "report.html", "trace.jsonl", "domain.pddl", "problem.pddl"} <= set(written)
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == list(written)


def test_bad_input_raises_the_documented_error() -> None:
    with pytest.raises(scaleplan.InputError, match="unknown scene"):
        scaleplan.plan("Switch off the light", scene="no-such-scene")
    with pytest.raises(scaleplan.InputError, match="unknown skills Fly"):
        scaleplan.plan("Switch off the light", robots=(scaleplan.Robot("r", frozenset({"Fly"})),))


def readme_python_example() -> str:
    section = re.search(r"^## Python API\n(.*?)^## ", (REPO / "README.md").read_text(), flags=re.S | re.M)
    assert section, "README.md has no '## Python API' section"
    block = re.search(r"```python\n(.*?)```", section.group(1), flags=re.S)
    assert block, "the Python API section has no python example"
    return block.group(1)


def test_the_readme_python_example_runs_as_written(tmp_path: Path) -> None:
    code = readme_python_example()
    assert len(code.strip().splitlines()) == 5
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "True" in done.stdout and "GoToObject" in done.stdout
    assert (tmp_path / "out" / "report.html").is_file() and (tmp_path / "out" / "plan.json").is_file()
