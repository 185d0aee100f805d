"""The HTTP transport under the OpenAI backend: a deadline, a size cap and one origin per model call.

The SDK's timeouts are per read, so a server dripping one byte a second holds a request for
as long as it likes, and nothing stops a body from growing to gigabytes. This transport:

- ends every request by the deadline of the model call it belongs to (:meth:`BoundedTransport.deadline`):
  connect and header reads wait at most the time left, and once the headers are in a timer shuts
  the socket at the deadline, however slowly the body drips;
- reads at most ``max_bytes`` of body (a larger ``Content-Length`` is refused before reading),
  asks for an uncompressed body and refuses a compressed one (a gzip bomb expands a thousandfold);
- refuses to send anything to another origin than the base URL's (a redirect elsewhere would carry
  the API key there).

Each refusal is a :class:`~scaleplan.errors.ModelError` raised from inside the SDK's call, which
lets it through unchanged.

>>> transport = BoundedTransport("http://127.0.0.1:8000/v1", max_bytes=1024)
>>> transport.remaining() is None
True
"""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from typing import Any

import httpx2

from scaleplan.errors import ModelError, ModelUnreachableError


class DeadlineExceeded(ModelUnreachableError):
    """The model call ran out of its time (``--llm-timeout``), retries included."""


class RefusedResponse(ModelError):
    """A response this transport will not read (too large, compressed) or a request it will not send."""


class ResponseTooLarge(RefusedResponse):
    """The server sent more than the response size cap."""


class OtherOriginError(RefusedResponse):
    """A redirect (or a request) to another scheme, host or port than the base URL's."""


def origin(url: httpx2.URL) -> tuple[str, str, int | None]:
    return url.scheme, url.host, url.port or {"http": 80, "https": 443}.get(url.scheme)


class _CallDeadline(threading.local):
    at: float | None = None


class BoundedTransport(httpx2.BaseTransport):
    """An ``httpx2`` transport with a per-call deadline, a body size cap and a single allowed origin."""

    def __init__(self, base_url: str, *, max_bytes: int, inner: httpx2.BaseTransport | None = None) -> None:
        self.max_bytes = max_bytes
        self._origin = origin(httpx2.URL(base_url))
        self._inner = inner if inner is not None else httpx2.HTTPTransport()
        self._deadline = _CallDeadline()

    @contextmanager
    def deadline(self, at: float) -> Iterator[None]:
        """Every request made in the block (retries too) ends by ``at`` (a ``time.monotonic()`` value)."""
        previous, self._deadline.at = self._deadline.at, at
        try:
            yield
        finally:
            self._deadline.at = previous

    def remaining(self) -> float | None:
        at = self._deadline.at
        return None if at is None else at - time.monotonic()

    def handle_request(self, request: httpx2.Request) -> httpx2.Response:
        target = origin(request.url)
        if target != self._origin:
            scheme, host, port = target
            raise OtherOriginError(
                f"the model server sent the request on to {scheme}://{host}:{port}, another origin than "
                "--base-url: not followed (it would carry the API key there); point --base-url at the final address")
        left = self.remaining()
        if left is not None:
            if left <= 0:
                raise DeadlineExceeded("no time left for another request")
            request.extensions["timeout"] = _capped(request.extensions.get("timeout", {}), left)
        request.headers["Accept-Encoding"] = "identity"
        response = self._inner.handle_request(request)
        try:
            self._check_headers(response)
        except RefusedResponse:
            response.close()
            raise
        stream = _BoundedBody(response, self.max_bytes, self._deadline.at)
        return httpx2.Response(status_code=response.status_code, headers=response.headers, stream=stream,
                               extensions=response.extensions)

    def _check_headers(self, response: httpx2.Response) -> None:
        encoding = response.headers.get("content-encoding", "identity").strip().lower()
        if encoding not in ("", "identity"):
            raise RefusedResponse(f"the model server sent a {encoding}-compressed body though an uncompressed one was "
                             "asked for; scaleplan does not expand compressed answers")
        length = response.headers.get("content-length", "")
        if length.isdigit() and len(length) < 20 and int(length) > self.max_bytes:
            raise ResponseTooLarge(f"the model server announced a {int(length)}-byte answer, more than the "
                                   f"{self.max_bytes}-byte cap; check --base-url and the model's max tokens")

    def close(self) -> None:
        self._inner.close()


def _capped(timeouts: Any, left: float) -> dict[str, float]:
    values = timeouts if isinstance(timeouts, dict) else {}
    return {phase: left if values.get(phase) is None else min(float(values[phase]), left)
            for phase in ("connect", "read", "write", "pool")}


class _BoundedBody(httpx2.SyncByteStream):
    """The body of one response: at most ``limit`` bytes, and no byte after the deadline."""

    def __init__(self, response: httpx2.Response, limit: int, deadline: float | None) -> None:
        self._response = response
        self._limit = limit
        self._deadline = deadline
        self._timer: threading.Timer | None = None
        sock = _socket_of(response)
        if deadline is not None and sock is not None:
            # The SDK's read timeout restarts with every byte; this ends a dripping body at the deadline.
            self._timer = threading.Timer(max(deadline - time.monotonic(), 0.0), _shut, (sock,))
            self._timer.daemon = True
            self._timer.start()

    def __iter__(self) -> Iterator[bytes]:
        received = 0
        try:
            for chunk in self._response.stream:  # type: ignore[union-attr]
                received += len(chunk)
                if received > self._limit:
                    raise ResponseTooLarge(f"the model server sent more than the {self._limit}-byte cap on an "
                                           "answer; check --base-url and the model's max tokens")
                if self._deadline is not None and time.monotonic() > self._deadline:
                    raise DeadlineExceeded("the answer was still arriving at the deadline")
                yield chunk
        except httpx2.HTTPError:
            if self._deadline is not None and time.monotonic() >= self._deadline:
                raise DeadlineExceeded("the answer was still arriving at the deadline") from None
            raise
        finally:
            self.close()

    def close(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
        self._response.close()


def _socket_of(response: httpx2.Response) -> socket.socket | None:
    stream = response.extensions.get("network_stream")
    try:
        sock = stream.get_extra_info("socket") if stream is not None else None
    except Exception:  # a transport without sockets (tests' mock transports)
        return None
    return sock if isinstance(sock, socket.socket) else None


def _shut(sock: socket.socket) -> None:
    with suppress(OSError):  # already closed
        sock.shutdown(socket.SHUT_RDWR)
