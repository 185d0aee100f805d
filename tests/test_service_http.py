"""`scaleplan serve` over real HTTP: health, a plan, bounded bodies, bad input, the per-request time limit."""

from __future__ import annotations

import http.client
import json
import subprocess
import sys
import threading
from collections.abc import Iterator

import pytest

from scaleplan.service import ServiceConfig, make_server


def call(port: int, method: str, path: str, body: bytes | None = None,
         headers: dict[str, str] | None = None) -> tuple[int, dict[str, object]]:
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=300)
    try:
        connection.request(method, path, body=body, headers=headers or {"Content-Type": "application/json"})
        response = connection.getresponse()
        return response.status, json.loads(response.read())
    finally:
        connection.close()


@pytest.fixture(scope="module")
def port() -> Iterator[int]:
    server, planner = make_server(ServiceConfig(port=0, max_body=2048, time_limit=120.0, warm_up=False))
    planner.start()
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield server.server_address[1]
    server.shutdown()
    server.server_close()
    planner.stop()


def test_health_and_a_plan(port: int) -> None:
    status, health = call(port, "GET", "/health")
    assert status == 200 and health["status"] == "ok"
    body = json.dumps({"instruction": "Put the apple in the fridge", "execute": True}).encode()
    status, outcome = call(port, "POST", "/plan", body)
    assert status == 200, outcome
    assert outcome["ok"] is True and outcome["score"]["complete"] is True  # type: ignore[index]
    assert outcome["terminal_actions"] == ["PutObject(Apple, Fridge)"]
    status, again = call(port, "POST", "/plan", body)  # the same worker answers again, the same way
    assert status == 200 and again["schedule"] == outcome["schedule"]
    assert call(port, "GET", "/health")[1]["warm"] is True


@pytest.mark.parametrize(("body", "status", "message"), [
    (b"not json", 400, "not JSON"),
    (b'["a list"]', 400, "must be a JSON object"),
    (b'{"instruction": "x", "colour": "red"}', 400, "unknown field 'colour'"),
    (b'{"instruction": "Switch off the light", "execute": "yes"}', 400, "wrong type"),
    (b'{"scene": "kitchen"}', 400, "instruction"),
    (b'{"instruction": "Switch off the light", "scene": "no-such-scene"}', 400, "unknown scene"),
    (b'{"instruction": "Switch off the light", "mode": "fast"}', 400, "unknown mode"),
    (b'{"instruction": "' + b"x" * 3000 + b'"}', 413, "the limit is 2048"),
])
def test_bad_requests_get_a_status_and_a_message(port: int, body: bytes, status: int, message: str) -> None:
    got, answer = call(port, "POST", "/plan", body)
    assert got == status and message in str(answer["error"]), answer


def test_unknown_paths(port: int) -> None:
    assert call(port, "GET", "/plan")[0] == 404
    assert call(port, "POST", "/health", b"{}")[0] == 404


def test_a_request_over_the_time_limit_gets_504_and_the_next_one_is_served() -> None:
    server, planner = make_server(ServiceConfig(port=0, time_limit=0.01, warm_up=False))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    port = server.server_address[1]
    try:
        status, answer = call(port, "POST", "/plan", b'{"instruction": "Switch off the light"}')
        assert status == 504 and "time limit" in str(answer["error"])
        planner.config = ServiceConfig(port=0, time_limit=120.0, warm_up=False)
        status, answer = call(port, "POST", "/plan", b'{"instruction": "Switch off the light"}')
        assert status == 200 and answer["ok"] is True
    finally:
        server.shutdown()
        server.server_close()
        planner.stop()


def test_the_command_refuses_bad_limits() -> None:
    done = subprocess.run([sys.executable, "-m", "scaleplan.cli.main", "serve", "--time-limit", "0"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "--time-limit must be a positive" in done.stderr
