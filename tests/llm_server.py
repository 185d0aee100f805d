"""A local OpenAI-compatible chat server for tests, with scripted behaviours.

It listens on 127.0.0.1 on an ephemeral port and answers ``POST /v1/chat/completions``
with the next :class:`Reply` of its script (or a function of the request body). Every
request body and its headers are recorded. Hanging and dripping replies wait on an event
that ``stop()`` sets and never last more than ``MAX_HANG_S``, so the server always shuts down
promptly. :data:`FAULTS` names one misbehaving reply per server fault (bodies that are not
JSON, truncated or nested 100 000 deep, ``Retry-After: nan``, a drip, a huge body, a redirect
to another origin, an answer echoing the API key).

    with ChatServer([Reply.json({"ok": True})]) as server:
        model = OpenAIChatModel("m", base_url=server.url, api_key="k")
"""

from __future__ import annotations

import json
import socket
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

MAX_HANG_S = 10.0


@dataclass(frozen=True)
class Reply:
    """One scripted response."""

    status: int = 200
    content: str = ""
    finish_reason: str = "stop"
    headers: tuple[tuple[str, str], ...] = ()
    error: str = ""  # the error message of a non-200 reply
    hang_s: float = 0.0  # wait this long (or until the server stops) before replying
    usage: tuple[int, int] = (11, 7)
    raw: bytes = b""  # a body sent as is (with raw_type), instead of a chat completion
    raw_type: str = "text/html"
    drip_s: float = 0.0  # send the body one byte at a time, this many seconds apart (bounded by MAX_HANG_S)
    huge_bytes: int = 0  # send a body of this many bytes (a JSON string that never ends)
    echo_key: bool = False  # "{key}" in the content becomes the API key the request carried

    @classmethod
    def json(cls, value: Any) -> Reply:
        return cls(content=json.dumps(value))

    @classmethod
    def text(cls, text: str, finish_reason: str = "stop") -> Reply:
        return cls(content=text, finish_reason=finish_reason)

    @classmethod
    def failure(cls, status: int, message: str = "scripted failure", **headers: str) -> Reply:
        return cls(status=status, error=message, headers=tuple((k.replace("_", "-"), v) for k, v in headers.items()))

    @classmethod
    def refusal(cls, text: str) -> Reply:
        return cls(content="\0refusal:" + text)

    @classmethod
    def hang(cls, seconds: float) -> Reply:
        return cls(hang_s=min(seconds, MAX_HANG_S), content="{}")

    @classmethod
    def body(cls, data: bytes, kind: str = "application/json") -> Reply:
        """A 200 reply whose body is ``data`` as is (not JSON, truncated JSON, deep nesting...)."""
        return cls(raw=data, raw_type=kind)

    @classmethod
    def drip(cls, every_s: float, content: str = "{}") -> Reply:
        return cls(drip_s=every_s, content=content)

    @classmethod
    def huge(cls, size: int) -> Reply:
        return cls(huge_bytes=size)

    @classmethod
    def redirect(cls, location: str, status: int = 307) -> Reply:
        return cls(status=status, error="moved", headers=(("Location", location),))


FAULTS: dict[str, Reply] = {
    "not-json": Reply.body(b"<html>this is not JSON</html>"),
    "truncated-json": Reply.body(b'{"id": "chatcmpl-1", "object": "chat.completion", "choices": [{"index": 0, "mess'),
    "deep-envelope": Reply.body(b"[" * 100_000 + b"]" * 100_000),
    "deep-answer": Reply.text("[" * 100_000 + "]" * 100_000),
    "empty-body": Reply.body(b""),
    "null-choices": Reply.body(b'{"choices": null}'),
    "retry-after-nan": Reply.failure(429, "slow down", Retry_After="nan"),
    "retry-after-inf": Reply.failure(429, "slow down", Retry_After="inf"),
    "retry-after-negative": Reply.failure(503, "busy", Retry_After="-5"),
    "status-500": Reply.failure(500, "boom"),
    "drip": Reply.drip(0.5),
    "huge-body": Reply.huge(64 * 1024 * 1024),
    "redirect-other-origin": Reply.redirect("http://127.0.0.2:9/v1/chat/completions"),
    "echo-key": Reply(content='{"key": "{key}"}', echo_key=True),
    "hang": Reply.hang(MAX_HANG_S),
}
"""One reply per server fault, by name (each repeated for every request by :func:`always`)."""


def always(reply: Reply) -> Callable[[dict[str, Any]], Reply]:
    """A behaviour that gives ``reply`` to every request."""
    return lambda body: reply


Behaviour = Sequence[Reply] | Callable[[dict[str, Any]], Reply]


@dataclass
class Received:
    body: dict[str, Any]
    headers: dict[str, str] = field(default_factory=dict)


class ChatServer:
    """A scripted OpenAI-compatible server in a background thread (a context manager)."""

    def __init__(self, behaviour: Behaviour) -> None:
        self.behaviour = behaviour
        self.received: list[Received] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._server: ThreadingHTTPServer | None = None
        self._thread: threading.Thread | None = None

    @property
    def url(self) -> str:
        assert self._server is not None, "start the server first"
        return f"http://127.0.0.1:{self._server.server_address[1]}/v1"

    def __enter__(self) -> ChatServer:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def start(self) -> None:
        server = ThreadingHTTPServer(("127.0.0.1", 0), _handler_for(self))
        server.daemon_threads = True
        self._server = server
        self._thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._server is not None:
            self._server.shutdown()
            self._server.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5)

    def next_reply(self, body: dict[str, Any], headers: dict[str, str]) -> Reply:
        with self._lock:
            self.received.append(Received(body, headers))
            if callable(self.behaviour):
                return self.behaviour(body)
            index = len(self.received) - 1
            if index >= len(self.behaviour):
                return Reply.failure(418, f"the test script has no reply for request {index + 1}")
            return self.behaviour[index]

    def wait(self, seconds: float) -> None:
        self._stop.wait(seconds)

    @property
    def stopped(self) -> bool:
        return self._stop.is_set()


def _handler_for(owner: ChatServer) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def log_message(self, format: str, *args: Any) -> None:
            pass  # keep test output clean

        def do_POST(self) -> None:
            length = int(self.headers.get("Content-Length", "0"))
            raw = self.rfile.read(length)
            try:
                body = json.loads(raw)
            except json.JSONDecodeError:
                body = {"unparsable": raw.decode("utf-8", "replace")}
            headers = {k.lower(): v for k, v in self.headers.items()}
            if self.path != "/v1/chat/completions":
                self._send(404, {"error": {"message": f"no route {self.path}"}}, ())
                return
            reply = owner.next_reply(body, headers)
            if reply.hang_s:
                owner.wait(reply.hang_s)
            if reply.status != 200:
                self._send(reply.status, {"error": {"message": reply.error, "type": "scripted"}}, reply.headers)
                return
            if reply.raw or reply.raw_type == "application/json":
                self._send_bytes(200, reply.raw, reply.raw_type, reply.headers)
                return
            if reply.huge_bytes:
                self._send_huge(reply.huge_bytes)
                return
            content = reply.content
            if reply.echo_key:
                content = content.replace("{key}", headers.get("authorization", "").removeprefix("Bearer "))
            message: dict[str, Any] = {"role": "assistant", "content": content}
            if reply.content.startswith("\0refusal:"):
                message = {"role": "assistant", "content": None, "refusal": reply.content.split(":", 1)[1]}
            payload = {
                "id": f"chatcmpl-{len(owner.received)}",
                "object": "chat.completion",
                "created": 0,
                "model": body.get("model", "?"),
                "choices": [
                    {
                        "index": 0,
                        "message": message,
                        "finish_reason": reply.finish_reason,
                    }
                ],
                "usage": {
                    "prompt_tokens": reply.usage[0],
                    "completion_tokens": reply.usage[1],
                    "total_tokens": sum(reply.usage),
                },
            }
            if reply.drip_s:
                self._drip(json.dumps(payload).encode("utf-8"), reply.drip_s)
                return
            self._send(200, payload, reply.headers)

        def _drip(self, data: bytes, every_s: float) -> None:
            started = time.monotonic()
            try:
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                for i in range(len(data)):
                    if owner.stopped or time.monotonic() - started > MAX_HANG_S:
                        break
                    self.wfile.write(data[i:i + 1])
                    self.wfile.flush()
                    owner.wait(every_s)
            except (BrokenPipeError, ConnectionResetError):
                pass

        def _send_huge(self, size: int) -> None:
            head = b'{"choices": [{"index": 0, "message": {"role": "assistant", "content": "'
            chunk = b"x" * 65536
            try:
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(size))
                self.end_headers()
                self.wfile.write(head)
                sent = len(head)
                while sent < size and not owner.stopped:
                    part = chunk[: size - sent]
                    self.wfile.write(part)
                    sent += len(part)
            except (BrokenPipeError, ConnectionResetError):
                pass

        def _send(self, status: int, payload: dict[str, Any], headers: Sequence[tuple[str, str]]) -> None:
            self._send_bytes(status, json.dumps(payload).encode("utf-8"), "application/json", headers)

        def _send_bytes(self, status: int, data: bytes, kind: str, headers: Sequence[tuple[str, str]]) -> None:
            try:
                self.send_response(status)
                self.send_header("Content-Type", kind)
                self.send_header("Content-Length", str(len(data)))
                for name, value in headers:
                    self.send_header(name, value)
                self.end_headers()
                self.wfile.write(data)
            except (BrokenPipeError, ConnectionResetError):
                pass  # the client gave up (a timeout test)

    return Handler


def closed_port_url() -> str:
    """The URL of a port on 127.0.0.1 where nothing listens (connections are refused)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    return f"http://127.0.0.1:{port}/v1"


def answer_by_schema(script: dict[str, list[Any]]) -> Any:
    """Replies by the request's schema name: the next of that stage's answers (the last one repeats)."""
    used: dict[str, int] = {}

    def reply(body: dict[str, Any]) -> Reply:
        fmt = body.get("response_format") or {}
        name = (fmt.get("json_schema") or {}).get("name", "")
        answers = script.get(name)
        if not answers:
            return Reply.text("I cannot help with that.")
        index = used.get(name, 0)
        used[name] = index + 1
        return Reply.json(answers[min(index, len(answers) - 1)])

    return reply
