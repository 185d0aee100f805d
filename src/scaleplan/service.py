"""``scaleplan serve``: the planner as a small HTTP JSON service on the local machine, kept warm between calls.

======================  =========================================================================
request                 answer
======================  =========================================================================
``GET /health``         ``{"status": "ok", "version": ..., "warm": true|false}``
``POST /plan``          the outcome as ``scaleplan plan --json`` prints it; the body is a JSON
                        object with the fields of ``scaleplan plan``: ``instruction`` (required),
                        ``scene``, ``robots``, ``llm``, ``base_url``, ``mode``, ``planner``,
                        ``execute``, ``sim``, ``llm_timeout``
======================  =========================================================================

Status codes: 200 a planned outcome (look at ``ok`` and ``failure`` inside, as with the CLI's exit codes),
400 bad input (not JSON, unknown field, unknown scene, ...), 404 no such path, 411 no Content-Length,
413 a body over the size limit, 502 the model backend unusable, 504 over the per-request time limit.

Planning runs in one worker process that stays alive between requests, so whatever loads once per process
(the reasoner's language models, the parsed domain, the model client) is loaded once. A request over the time
limit ends that worker (the only way to stop a computation in Python); the next request starts a new one.
Requests are served one at a time; one waiting longer than the time limit for its turn gets 504 too. A new
worker's start (imports and the warm-up plan) is not counted against the request that waits for it.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from multiprocessing.connection import Connection
from typing import Any

from scaleplan import __version__
from scaleplan.errors import InputError, ModelError, ScaleplanError

FIELDS: Mapping[str, type | tuple[type, ...]] = {
    "instruction": str, "scene": str, "robots": (str, type(None)), "llm": str, "base_url": (str, type(None)),
    "mode": str, "planner": str, "execute": bool, "sim": str, "llm_timeout": (int, float),
}
WARM_UP = "Switch off the light"


@dataclass(frozen=True)
class ServiceConfig:
    host: str = "127.0.0.1"
    port: int = 8765
    max_body: int = 64 * 1024  # bytes
    time_limit: float = 120.0  # seconds of planning per request (and at most that long waiting for a turn)
    warm_up: bool = True  # plan one instruction when a worker starts, so the first request is warm too
    start_limit: float = 300.0  # seconds a new worker may take to import and warm up


def request_fields(body: bytes) -> dict[str, Any]:
    """The plan request in a body, checked; InputError saying what is wrong.

    >>> request_fields(b'{"instruction": "Switch off the light", "execute": true}')
    {'instruction': 'Switch off the light', 'execute': True}
    >>> request_fields(b'{"instruction": "x", "colour": "red"}')
    Traceback (most recent call last):
    ...
    scaleplan.errors.InputError: unknown field 'colour'; known: instruction, scene, robots, llm, base_url, mode, \
planner, execute, sim, llm_timeout
    """
    try:
        fields = json.loads(body.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise InputError(f"the body is not JSON ({exc})") from None
    if not isinstance(fields, dict):
        raise InputError('the body must be a JSON object like {"instruction": "Switch off the light"}')
    for name, value in fields.items():
        if name not in FIELDS:
            raise InputError(f"unknown field {name!r}; known: {', '.join(FIELDS)}")
        wanted = FIELDS[name]
        if not isinstance(value, wanted) or (isinstance(value, bool) and wanted is not bool):
            raise InputError(f"field {name!r} has the wrong type ({type(value).__name__})")
    if not isinstance(fields.get("instruction"), str) or not fields["instruction"].strip():
        raise InputError('"instruction" is required: the task in plain English')
    return fields


def plan_json(fields: Mapping[str, Any]) -> dict[str, Any]:
    """Plan one request (in the worker process); the outcome as ``plan --json`` prints it."""
    from scaleplan.pipeline.outcome import Mode
    from scaleplan.pipeline.report import outcome_json
    from scaleplan.pipeline.request import PlanRequest
    from scaleplan.pipeline.run import plan_instruction

    options = dict(fields)
    try:
        mode = Mode(options.pop("mode", Mode.VERIFIED.value))
    except ValueError:
        raise InputError(f"unknown mode {fields['mode']!r}: choose verified or scale-plan") from None
    if "llm_timeout" in options:
        options["llm_timeout"] = float(options["llm_timeout"])
        if not 0 < options["llm_timeout"] < float("inf"):
            raise InputError("llm_timeout must be a positive number of seconds")
    outcome, _ = plan_instruction(PlanRequest(mode=mode, **options))
    return outcome_json(outcome)


def _serve_worker(conn: Connection, warm_up: bool) -> None:
    """The worker process: answer plan requests from ``conn`` until it closes."""
    if warm_up:
        with contextlib.suppress(ScaleplanError):  # a warm-up that fails only means a cold first request
            plan_json({"instruction": WARM_UP})
    conn.send(("ready", None))
    while True:
        try:
            fields = conn.recv()
        except EOFError:
            return
        try:
            conn.send(("ok", plan_json(fields)))
        except InputError as exc:
            conn.send(("input", str(exc)))
        except ModelError as exc:
            conn.send(("model", str(exc)))
        except ScaleplanError as exc:
            conn.send(("error", str(exc)))
        except Exception as exc:  # a bug: say what, never a traceback to the client
            conn.send(("error", f"internal error: {type(exc).__name__}: {exc}"))


class Planner:
    """The warm worker process and the lock that serves one request at a time."""

    def __init__(self, config: ServiceConfig) -> None:
        self.config = config
        self._lock = threading.Lock()
        self._process: multiprocessing.process.BaseProcess | None = None
        self._conn: Connection | None = None
        self.warm = False

    def start(self) -> None:
        context = multiprocessing.get_context("spawn")  # no fork of a threaded server
        parent, child = context.Pipe()
        self._process = context.Process(target=_serve_worker, args=(child, self.config.warm_up), daemon=True)
        self._process.start()
        child.close()
        self._conn = parent
        self.warm = False

    def stop(self) -> None:
        if self._process is not None:
            self._process.kill()
            self._process.join(5)
        if self._conn is not None:
            self._conn.close()
        self._process = self._conn = None

    def ready(self) -> bool:
        """Whether the worker has started and warmed up (never waits)."""
        if not self.warm and self._lock.acquire(blocking=False):
            try:
                if self._conn is not None and self._conn.poll(0):
                    self._conn.recv()  # "ready"
                    self.warm = True
            except (EOFError, OSError):
                self.stop()
            finally:
                self._lock.release()
        return self.warm

    def plan(self, fields: Mapping[str, Any]) -> tuple[str, Any]:
        """("ok", outcome JSON), ("input" | "model" | "error", message), or ("timeout", message)."""
        if not self._lock.acquire(timeout=self.config.time_limit):
            return "timeout", f"the planner stayed busy for the whole time limit ({self.config.time_limit:g} s)"
        try:
            if self._process is None or not self._process.is_alive():
                self.stop()
                self.start()
            conn = self._conn
            assert conn is not None
            if not self.warm:
                if not conn.poll(self.config.start_limit):
                    self.stop()
                    return "timeout", f"the planner did not start within {self.config.start_limit:g} s"
                conn.recv()  # "ready"
                self.warm = True
            conn.send(dict(fields))
            if not conn.poll(self.config.time_limit):
                self.stop()  # the only way to stop it; the next request starts a fresh worker
                return "timeout", f"planning took longer than the time limit ({self.config.time_limit:g} s)"
            kind, value = conn.recv()
            return str(kind), value
        except (EOFError, OSError) as exc:
            self.stop()
            return "error", f"the planner process ended unexpectedly ({exc})"
        finally:
            self._lock.release()


STATUS = {"ok": HTTPStatus.OK, "input": HTTPStatus.BAD_REQUEST, "model": HTTPStatus.BAD_GATEWAY,
          "timeout": HTTPStatus.GATEWAY_TIMEOUT, "error": HTTPStatus.INTERNAL_SERVER_ERROR}


def make_server(config: ServiceConfig) -> tuple[ThreadingHTTPServer, Planner]:
    """The HTTP server (not yet serving) and its planner; ``server.server_address`` has the port bound."""
    planner = Planner(config)

    class Handler(BaseHTTPRequestHandler):
        server_version = f"scaleplan/{__version__}"

        def answer(self, status: HTTPStatus, document: object) -> None:
            body = (json.dumps(document, sort_keys=True) + "\n").encode()
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def error(self, status: HTTPStatus, message: str) -> None:
            self.answer(status, {"error": message, "status": status.value})

        def do_GET(self) -> None:
            if self.path != "/health":
                self.error(HTTPStatus.NOT_FOUND, "no such path: GET /health or POST /plan")
                return
            self.answer(HTTPStatus.OK, {"status": "ok", "version": __version__, "warm": planner.ready()})

        def do_POST(self) -> None:
            if self.path != "/plan":
                self.error(HTTPStatus.NOT_FOUND, "no such path: GET /health or POST /plan")
                return
            length = self.headers.get("Content-Length")
            if length is None or not length.strip().isdigit():
                self.error(HTTPStatus.LENGTH_REQUIRED, "send the body with a Content-Length header")
                return
            if int(length) > config.max_body:
                self.error(HTTPStatus.REQUEST_ENTITY_TOO_LARGE,
                           f"the body is {int(length)} bytes; the limit is {config.max_body}")
                self.close_connection = True
                return
            try:
                fields = request_fields(self.rfile.read(int(length)))
            except InputError as exc:
                self.error(HTTPStatus.BAD_REQUEST, str(exc))
                return
            kind, value = planner.plan(fields)
            if kind == "ok":
                self.answer(HTTPStatus.OK, value)
            else:
                self.error(STATUS.get(kind, HTTPStatus.INTERNAL_SERVER_ERROR), str(value))

    server = ThreadingHTTPServer((config.host, config.port), Handler)
    server.daemon_threads = True
    return server, planner
