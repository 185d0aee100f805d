"""The HTML pages in a real browser: headless Chromium loads report.html (a run's and a benchmark's) and the
action graph page, with no console message; the DOM holds the SVG elements; the screenshot is not blank and
shows the pages' colours. Skips, saying so, when no Chromium is installed (scripts/test installs Debian's
``chromium`` when it runs as root)."""

from __future__ import annotations

import shutil
import struct
import subprocess
import zlib
from pathlib import Path

import pytest

import scaleplan
from scaleplan.bench.jobs import Cause, JobKey, JobResult, JobStatus
from scaleplan.domains import load_domain
from scaleplan.graph.action_graph import action_graph
from scaleplan.pages.bench_page import bench_page
from scaleplan.pages.graph_picture import KEPT, action_graph_page
from scaleplan.pages.svg import colour

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


@pytest.fixture(scope="module")
def browser() -> str:
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    pytest.skip("no Chromium: install Debian's 'chromium' package (scripts/test does so when run as root)")


def render(browser: str, page: Path, shot: Path) -> tuple[str, str]:
    """(DOM after load, browser log) of ``page``; its screenshot is written to ``shot``."""
    flags = ["--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1200,2400",
             "--force-device-scale-factor=0.5",  # a quarter of the pixels to decode; flat colours stay exact
             "--enable-logging=stderr", "--v=0", "--no-first-run", f"--user-data-dir={shot.parent / 'profile'}"]
    done = subprocess.run([browser, *flags, f"--screenshot={shot}", "--dump-dom", page.as_uri()],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout, done.stderr


def pixels(png: bytes) -> list[tuple[int, int, int]]:
    """The RGB pixels of an 8-bit RGB or RGBA PNG (what Chromium writes), filters undone."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    at, data, width, height, channels = 8, b"", 0, 0, 3
    while at < len(png):
        length, kind = struct.unpack(">I4s", png[at:at + 8])
        chunk = png[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour_type = struct.unpack(">IIBB", chunk[:10])
            assert depth == 8 and colour_type in (2, 6)
            channels = 3 if colour_type == 2 else 4
        elif kind == b"IDAT":
            data += chunk
        at += 12 + length
    raw, stride, out = zlib.decompress(data), width * channels, []
    previous = bytearray(stride)
    for row in range(height):
        kind, line = raw[row * (stride + 1)], bytearray(raw[row * (stride + 1) + 1:(row + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up, corner = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                guess = min((abs(p - left), 0, left), (abs(p - up), 1, up), (abs(p - corner), 2, corner))[2]
                line[i] = (line[i] + guess) & 255
        out += [tuple(line[i:i + 3]) for i in range(0, stride, channels * 4)]  # every 4th pixel is plenty
        previous = line
    return out  # type: ignore[return-value]


def rgb(hex_colour: str) -> tuple[int, int, int]:
    return int(hex_colour[1:3], 16), int(hex_colour[3:5], 16), int(hex_colour[5:7], 16)


def check_screenshot(shot: Path, colours: list[str]) -> None:
    seen = pixels(shot.read_bytes())
    drawn = sum(p != (255, 255, 255) for p in seen)
    assert drawn > len(seen) * 0.02, f"{shot.name}: the page looks blank ({drawn} of {len(seen)} pixels drawn)"
    present = set(seen)
    for wanted in colours:
        assert rgb(wanted) in present, f"{shot.name}: no pixel of {wanted}: the SVG did not render"


def test_plan_report_renders(browser: str, tmp_path: Path) -> None:
    outcome = scaleplan.plan("Put the apple in the fridge and switch off the light", execute=True)
    outcome.write(tmp_path / "out")
    dom, log = render(browser, tmp_path / "out" / "report.html", tmp_path / "plan.png")
    assert "CONSOLE" not in log, log
    assert dom.count("<svg") == 3  # Gantt chart, action graph, map
    # eight steps and the CloseObject(Fridge) of the tidy-up
    assert dom.count('class="step"') == 9 and 'class="strict-edge"' in dom and 'class="relaxed-edge"' in dom
    assert dom.count('class="node kept"') == len(outcome.filtered.kept_actions)  # type: ignore[union-attr]
    assert dom.count('class="used-object"') >= 3 and dom.count('class="robot-start"') == 3
    assert "☑ Fridge contains Apple" in dom
    check_screenshot(tmp_path / "plan.png", [KEPT, colour(0)])


def _job(task: str, method: str, category: str, complete: bool, clutter: int, planning: float) -> JobResult:
    return JobResult(JobKey(task, method, 0, clutter, "offline"), JobStatus.RAN, category=category, complete=complete,
                     gcr=1.0 if complete else 0.5, er=1.0, goals=2, planning_seconds=planning,
                     cause=Cause.NONE if complete else Cause.GROUNDING)


def test_bench_report_renders(browser: str, tmp_path: Path) -> None:
    jobs = [_job(f"t{i}", method, category, i % 3 != 0, clutter, 0.1 * (1 + clutter / 10) * (3 if method == "no-ef"
                                                                                           else 1))
            for i, category in enumerate(("simple", "simple", "complex", "vague"))
            for method in ("scale-plan", "no-ef") for clutter in (0, 100)]
    page = tmp_path / "report.html"
    page.write_text(bench_page(jobs, paper=True))
    dom, log = render(browser, page, tmp_path / "bench.png")
    assert "CONSOLE" not in log, log
    assert dom.count("<svg") == 7  # TCR, GCR, ER, planning time, two clutter curves, failure causes
    assert dom.count('class="bar"') > 20 and dom.count('class="line"') == 4
    assert "paper scale-plan" in dom
    check_screenshot(tmp_path / "bench.png", [colour(0), colour(1), colour(2)])


def test_action_graph_page_renders(browser: str, tmp_path: Path) -> None:
    graph = action_graph(load_domain("household"))
    page = tmp_path / "graph.html"
    page.write_text(action_graph_page(graph))
    dom, log = render(browser, page, tmp_path / "graph.png")
    assert "CONSOLE" not in log, log
    assert dom.count('class="strict-edge"') == len(graph.strict_edges)
    assert dom.count('class="relaxed-edge"') == len(graph.relaxed_edges)
    check_screenshot(tmp_path / "graph.png", ["#333333"])

