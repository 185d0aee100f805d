"""The whole pipeline against an OpenAI-compatible server over real HTTP on 127.0.0.1.

The server answers each stage from the plunger fixture (a decomposition missing the
cabinet's opening); verified mode repairs it. The API key must not leak into outputs.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llm_server import ChatServer, answer_by_schema
from scaleplan.pipeline.outcome import Mode
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction

FIXTURE = Path(__file__).parent / "fixtures" / "scripted" / "plunger_cabinet_light.json"
SECRET = "sk-test-do-not-leak-1234567890"


def test_verified_plan_over_http(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    script = json.loads(FIXTURE.read_text())
    task = script.pop("_task")[0]
    monkeypatch.setenv("SCALEPLAN_API_KEY", SECRET)
    monkeypatch.setenv("SCALEPLAN_CACHE", str(tmp_path / "cache.sqlite"))
    with ChatServer(answer_by_schema(script)) as server:
        request = PlanRequest(task["instruction"], scene=task["scene"], llm="openai:test-model",
                              base_url=server.url, mode=Mode.VERIFIED, execute=True)
        outcome, artefacts = plan_instruction(request)
        assert server.received, "no request reached the server"
        assert all(r.headers.get("authorization", r.headers.get("Authorization", "")).endswith(SECRET)
                   for r in server.received)
    assert outcome.failure is None, outcome.failure
    assert any(a.name == "openobject" for r in outcome.repairs for a in r.inserted)
    assert outcome.score is not None and outcome.score.complete
    assert outcome.model_seconds > 0
    for text in artefacts.values():
        assert SECRET not in text
    assert SECRET.encode() not in (tmp_path / "cache.sqlite").read_bytes()
