"""Start-up: a command imports only what it uses (timings are benchmarks/startup.py's business, not a test's)."""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pytest

from scaleplan.cli.main import COMMANDS, build_parser, command_of
from scaleplan.domains import DOMAINS, load_domain
from scaleplan.pddl.parse import read_domain

PROBE = """
import sys
from scaleplan.cli.main import main
try:
    code = main(sys.argv[1:])
except SystemExit as exit:
    code = exit.code
print("MODULES", " ".join(sorted(m for m in sys.modules if m.startswith(("scaleplan.", "openai")))))
"""


def loaded_by(*argv: str) -> set[str]:
    done = subprocess.run([sys.executable, "-c", PROBE, *argv], capture_output=True, text=True, timeout=300)
    line = next(x for x in done.stdout.splitlines() if x.startswith("MODULES"))
    return set(line.split()[1:])


def test_version_and_help_import_no_subcommand_and_no_openai() -> None:
    for argv in (["--version"], ["--help"]):
        loaded = loaded_by(*argv)
        assert not {m for m in loaded if m.startswith("openai")}, argv
        assert not {m for m, _ in COMMANDS.values()} & loaded, argv
        assert "scaleplan.pipeline.run" not in loaded


def test_graph_imports_only_its_module_and_offline_plan_never_openai() -> None:
    loaded = loaded_by("graph", "--domain", "household")
    assert "scaleplan.cli.graph" in loaded
    assert not ({m for m, _ in COMMANDS.values()} - {"scaleplan.cli.graph"}) & loaded
    plan = loaded_by("plan", "Switch off the light")
    assert "scaleplan.pipeline.run" in plan and not {m for m in plan if m.startswith("openai")}


@pytest.mark.parametrize(("argv", "command"), [
    (["--data-dir", "plan", "graph"], "graph"), (["plan", "x"], "plan"), (["--version"], None), ([], None),
    (["florp"], None)])
def test_command_of_skips_the_global_options(argv: list[str], command: str | None) -> None:
    assert command_of(argv) == command


def test_the_full_parser_still_knows_every_subcommand() -> None:
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(action.choices) == set(COMMANDS)
    for name, sub in action.choices.items():
        assert callable(sub.get_default("run")), name
        assert sub.description, f"{name} has no description (its module docstring)"


def test_parsed_domain_cache_gives_the_same_domain_and_survives_a_corrupt_file(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import scaleplan.domains as domains

    monkeypatch.setenv(domains.CACHE_DIR_VAR, str(tmp_path))
    domains._read_builtin.cache_clear()
    first = load_domain("household")
    kept = list((tmp_path / "domains").iterdir())
    assert len(kept) == 1 and first == read_domain(DOMAINS["household"])
    kept[0].write_bytes(b"not a pickle")
    domains._read_builtin.cache_clear()
    assert load_domain("household") == first
    domains._read_builtin.cache_clear()
