"""Any OpenAI-compatible chat endpoint (OpenAI, vLLM, Ollama ``/v1``, llama.cpp server, LM Studio).

Structured output degrades per server: JSON-schema ``response_format`` first; when the
server rejects it (a 400/422 naming ``response_format``) JSON mode; when that is rejected
too, plain text from which the first JSON value is extracted. The working mode is
remembered for the life of the backend object. Retries (429, 5xx, connection errors,
timeouts) are ours, with exponential backoff; the SDK's own retries are off.

``timeout_s`` is the whole time one :meth:`OpenAIChatModel.complete` may take, retries and
fallbacks included, however the server behaves (silent, dripping, redirecting); bodies are capped
at ``max_response_bytes``; see :mod:`scaleplan.llm.bounded_http`.

The API key is kept out of ``repr``, error messages, the cache and the call log.

>>> backend = OpenAIChatModel("llama3", base_url="http://127.0.0.1:8000/v1", api_key="sk-secret")
>>> "sk-secret" in repr(backend)
False
>>> backend.identity.endpoint
'http://127.0.0.1:8000/v1'
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Mapping
from enum import Enum
from typing import TYPE_CHECKING, Any
from urllib.parse import urlsplit, urlunsplit

import httpx2

from scaleplan.errors import InputError, MissingAPIKeyError, ModelError, ModelUnreachableError
from scaleplan.llm.bounded_http import BoundedTransport, DeadlineExceeded, RefusedResponse
from scaleplan.llm.protocol import Message, ModelAnswer, ModelIdentity, ModelRequest, thaw
from scaleplan.llm.schema import NoJSONError, extract_json, root_type
from scaleplan.printable import printable

if TYPE_CHECKING:  # the SDK is imported only when a model is called: offline runs never load it
    import openai

OPENAI_BASE_URL = "https://api.openai.com/v1"
BASE_URL_VAR = "SCALEPLAN_BASE_URL"
KEY_VARS = ("SCALEPLAN_API_KEY", "OPENAI_API_KEY")
PLACEHOLDER_KEY = "not-needed"  # local servers accept any key; the SDK insists on one
MAX_RETRY_AFTER_S = 20.0  # a Retry-After longer than this is not waited for: we give up instead
DEFAULT_TIMEOUT_S = 60.0
"""Default seconds for one model call, retries included (``--llm-timeout``)."""
CONNECT_TIMEOUT_S = 5.0
MAX_RESPONSE_BYTES = 4 * 1024 * 1024
"""Largest answer body read (an answer of max_tokens=4096 is about 20 KB)."""


class OutputMode(Enum):
    """How the server is asked for JSON, best first."""

    JSON_SCHEMA = "json_schema"
    JSON_OBJECT = "json_object"
    TEXT = "text"


_NEXT_MODE = {OutputMode.JSON_SCHEMA: OutputMode.JSON_OBJECT, OutputMode.JSON_OBJECT: OutputMode.TEXT}
_FORMAT_WORDS = ("response_format", "response format", "json_schema", "json_object", "structured output")


def endpoint_of(base_url: str) -> str:
    """The base URL without credentials, query or trailing slash (what logs and the cache may see).

    >>> endpoint_of("https://user:pw@example.org:8443/v1/?key=abc")
    'https://example.org:8443/v1'
    """
    parts = urlsplit(base_url)
    host = parts.hostname or ""
    netloc = f"{host}:{parts.port}" if parts.port else host
    return urlunsplit((parts.scheme, netloc, parts.path.rstrip("/"), "", ""))


def check_base_url(base_url: str) -> str:
    """``base_url`` if it is an http(s) URL with a host and a valid port; an :class:`InputError` naming the fault.

    >>> check_base_url("http://localhost:11434/v1")
    'http://localhost:11434/v1'
    >>> try:
    ...     check_base_url("http://127.0.0.1:99999/v1")
    ... except InputError as error:
    ...     str(error).split(";")[0]
    "--base-url 'http://127.0.0.1:99999/v1' is not a usable URL (Port out of range 0-65535)"
    """
    shown = repr(printable(base_url, 120))
    fix = "write it like http://localhost:8000/v1"
    if not base_url.isprintable() or any(c.isspace() for c in base_url):
        raise InputError(f"--base-url {shown} has spaces or control characters; {fix}")
    try:
        parts = urlsplit(base_url)
        parts.port  # noqa: B018 - raises ValueError for a port out of range or not a number
    except ValueError as exc:
        raise InputError(f"--base-url {shown} is not a usable URL ({exc}); {fix}") from None
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise InputError(f"--base-url {shown} is not an http:// or https:// URL with a host; {fix}")
    return base_url


def resolve_api_key(base_url: str, env: Mapping[str, str]) -> str:
    """The key from ``SCALEPLAN_API_KEY`` or ``OPENAI_API_KEY``; a placeholder for other servers.

    The official OpenAI endpoint without a key is a :class:`MissingAPIKeyError`; a key an HTTP header
    cannot carry (non-ASCII, a space or a line break) is an :class:`InputError` that never shows the key.
    """
    for name in KEY_VARS:
        key = env.get(name)
        if key:
            if not (key.isascii() and key.isprintable()) or any(c.isspace() for c in key):
                raise InputError(f"the API key in {name} has a non-ASCII character, a space or a line break, which "
                                 f"an HTTP header cannot carry; set {name} to the key alone")
            return key
    if urlsplit(base_url).hostname == urlsplit(OPENAI_BASE_URL).hostname:
        raise MissingAPIKeyError(
            f"no API key for {endpoint_of(base_url)}: set {' or '.join(KEY_VARS)}, "
            f"or point --base-url/{BASE_URL_VAR} at a local OpenAI-compatible server"
        )
    return PLACEHOLDER_KEY


class OpenAIChatModel:
    """A chat model behind an OpenAI-compatible HTTP API.

    The HTTP client is created on the first :meth:`complete` (constructors do no I/O);
    :meth:`close` (or ``with``) releases it.
    """

    backend_name = "openai"

    def __init__(
        self,
        model: str,
        *,
        base_url: str = OPENAI_BASE_URL,
        api_key: str,
        timeout_s: float = DEFAULT_TIMEOUT_S,
        max_retries: int = 3,
        backoff_s: float = 1.0,
        sleep: Callable[[float], None] = time.sleep,
        max_response_bytes: int = MAX_RESPONSE_BYTES,
    ) -> None:

        if not model:
            raise ValueError("the openai backend needs a model name: --llm openai:MODEL")
        if timeout_s <= 0 or max_retries < 0 or backoff_s < 0:
            raise ValueError("timeout must be positive, retries and backoff non-negative")
        self.model = model
        self.base_url = base_url
        self.timeout_s = timeout_s
        self.max_retries = max_retries
        self.backoff_s = backoff_s
        self.mode = OutputMode.JSON_SCHEMA
        self._max_tokens_param = "max_tokens"
        self._api_key = api_key
        self._sleep = sleep
        self.max_response_bytes = max_response_bytes
        self._client: openai.OpenAI | None = None
        self._transport: BoundedTransport | None = None

    def __repr__(self) -> str:
        return f"OpenAIChatModel(model={self.model!r}, endpoint={self.identity.endpoint!r}, mode={self.mode.value})"

    def __enter__(self) -> OpenAIChatModel:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["_client"] = None  # each process opens its own connections
        state["_transport"] = None
        return state

    def close(self) -> None:
        if self._client is not None:
            self._client.close()
            self._client = None
            self._transport = None

    @property
    def identity(self) -> ModelIdentity:
        return ModelIdentity(self.backend_name, self.model, endpoint_of(self.base_url))

    def complete(self, request: ModelRequest) -> ModelAnswer:
        started = time.monotonic()
        client, transport = self._connect()
        try:
            with transport.deadline(started + self.timeout_s):
                response = self._create_with_fallbacks(client, request, started + self.timeout_s)
        except DeadlineExceeded as exc:
            raise ModelUnreachableError(
                f"model server {self.identity.endpoint} (model {self.model!r}) did not finish answering within "
                f"{self.timeout_s:g} s ({exc}); raise --llm-timeout or check the server's load") from None
        except RefusedResponse as exc:  # from the transport: too large, another origin, compressed
            raise type(exc)(f"model server {self.identity.endpoint}: {self._redact(str(exc))}") from None
        latency = time.monotonic() - started
        text, finish, refusal = self._read(response)
        text = self._redact(text)
        value: Any = None
        parse_error = ""
        try:
            value = extract_json(text, root=root_type(request.schema))
        except NoJSONError as exc:
            parse_error = f"the model refused: {refusal}" if refusal else str(exc)
            if finish == "length":
                parse_error += f" (the answer hit max_tokens={request.max_tokens})"
        usage = getattr(response, "usage", None)
        return ModelAnswer(
            value=value,
            text=text,
            backend=self.backend_name,
            model=self.model,
            prompt_tokens=_count(getattr(usage, "prompt_tokens", 0)),
            completion_tokens=_count(getattr(usage, "completion_tokens", 0)),
            latency_s=latency,
            parse_error=parse_error,
            extra={"finish_reason": finish, "output_mode": self.mode.value},
        )

    def _read(self, response: Any) -> tuple[str, str, str]:
        """Answer text, finish reason and refusal of a chat completion, or a ModelError if it is not one."""
        try:
            choice = response.choices[0]
            text = choice.message.content or ""
            refusal = getattr(choice.message, "refusal", None) or ""
            finish = choice.finish_reason or ""
        except (AttributeError, TypeError, IndexError, KeyError):
            text = None
        if not isinstance(text, str) or not isinstance(refusal, str) or not isinstance(finish, str):
            raise ModelError(
                f"{self.identity.endpoint} did not answer like an OpenAI chat-completions endpoint; "
                "check --base-url (it is the part before /chat/completions, usually ending in /v1)"
            )
        return text, finish, refusal

    def _create_with_fallbacks(self, client: openai.OpenAI, request: ModelRequest, deadline: float) -> Any:
        import openai

        while True:
            try:
                return self._create_with_retries(client, request, deadline)
            except openai.APIStatusError as exc:
                if exc.status_code not in (400, 422):
                    raise self._status_error(exc) from None
                detail = self._redact(_error_text(exc)).lower()
                if self.mode in _NEXT_MODE and any(word in detail for word in _FORMAT_WORDS):
                    self.mode = _NEXT_MODE[self.mode]
                    continue
                if self._max_tokens_param == "max_tokens" and "max_completion_tokens" in detail:
                    self._max_tokens_param = "max_completion_tokens"
                    continue
                raise self._status_error(exc) from None
            except openai.APIResponseValidationError as exc:
                raise ModelError(f"model server {self.identity.endpoint} did not answer like an OpenAI "
                                 f"chat-completions endpoint ({self._redact(str(exc))[:200]}); check --base-url"
                                 ) from None
            except openai.OpenAIError as exc:  # anything else the SDK can raise: still our error, still no key
                raise ModelError(f"model server {self.identity.endpoint} failed: {self._redact(str(exc))[:300]}"
                                 ) from None
            except (ValueError, RecursionError) as exc:  # a body the SDK cannot decode (not JSON, cut short)
                raise ModelError(
                    f"model server {self.identity.endpoint} sent a body that is not a chat completion "
                    f"({_short(exc)}); check --base-url (it is the part before /chat/completions)") from None

    def _create_with_retries(self, client: openai.OpenAI, request: ModelRequest, deadline: float) -> Any:
        import openai

        kwargs = self._arguments(request)
        attempt = 0
        while True:
            try:
                return client.chat.completions.create(**kwargs)
            except (openai.RateLimitError, openai.InternalServerError, openai.APIConnectionError) as exc:
                delay = self._delay(exc, attempt)
                if delay is not None and time.monotonic() + delay >= deadline:
                    delay = None  # waiting would use up the call's time
                if attempt >= self.max_retries or delay is None:
                    raise self._unreachable(exc, attempt + 1) from None
                self._sleep(delay)
                attempt += 1

    def _arguments(self, request: ModelRequest) -> dict[str, Any]:
        messages = [m.to_json() for m in request.messages]
        if self.mode is not OutputMode.JSON_SCHEMA:
            # Without schema enforcement the model must at least be told the schema.
            schema_text = json.dumps(thaw(request.schema), sort_keys=True)
            note = Message("system", f"Answer with JSON only, following this JSON schema: {schema_text}")
            messages.append(note.to_json())
        kwargs: dict[str, Any] = {
            "model": self.model,
            "messages": messages,
            "temperature": request.temperature,
            self._max_tokens_param: request.max_tokens,
        }
        if request.seed is not None:
            kwargs["seed"] = request.seed
        if self.mode is OutputMode.JSON_SCHEMA:
            kwargs["response_format"] = {
                "type": "json_schema",
                "json_schema": {
                    "name": request.schema_name,
                    "schema": thaw(request.schema),
                    "strict": _strict_compatible(request.schema),
                },
            }
        elif self.mode is OutputMode.JSON_OBJECT:
            kwargs["response_format"] = {"type": "json_object"}
        return kwargs

    def _connect(self) -> tuple[openai.OpenAI, BoundedTransport]:
        import openai

        if self._client is None or self._transport is None:
            self._transport = BoundedTransport(self.base_url, max_bytes=self.max_response_bytes)
            timeout = httpx2.Timeout(self.timeout_s, connect=min(CONNECT_TIMEOUT_S, self.timeout_s))
            http = httpx2.Client(transport=self._transport, timeout=timeout, follow_redirects=True)
            self._client = openai.OpenAI(
                api_key=self._api_key, base_url=self.base_url, timeout=timeout, max_retries=0, http_client=http
            )
        return self._client, self._transport

    def _delay(self, exc: Exception, attempt: int) -> float | None:
        """Seconds to wait before the next try; None when the server asks for longer than we wait."""
        delay = self.backoff_s * (2**attempt)
        response = getattr(exc, "response", None)
        header = response.headers.get("retry-after") if response is not None else None
        if header is not None:
            try:
                asked = float(header)
            except ValueError:
                return delay  # an HTTP date: not worth parsing, back off as usual
            if math.isnan(asked):
                return delay
            if asked > MAX_RETRY_AFTER_S:
                return None
            delay = max(asked, 0.0)
        return delay

    def _unreachable(self, exc: Exception, tries: int) -> ModelUnreachableError:
        import openai

        where = f"model server {self.identity.endpoint} (model {self.model!r})"
        if isinstance(exc, openai.APITimeoutError):
            why = f"did not answer within {self.timeout_s:g} s"
            fix = "raise --llm-timeout or check the server's load"
        elif isinstance(exc, openai.APIConnectionError):
            why = f"cannot be reached ({_connection_cause(exc)})"
            fix = f"start the server or fix --base-url/{BASE_URL_VAR}"
        else:
            status = getattr(exc, "status_code", "?")
            detail = _error_text(exc) if isinstance(exc, openai.APIError) else str(exc)
            why = f"kept answering HTTP {status}: {self._redact(detail)[:200]}"
            fix = "wait and retry, or use another model"
        return ModelUnreachableError(f"{where} {why} ({tries} tries); {fix}")

    def _status_error(self, exc: openai.APIStatusError) -> ModelError:
        where = f"model server {self.identity.endpoint}"
        detail = self._redact(_error_text(exc))[:300]
        if exc.status_code in (401, 403):
            return MissingAPIKeyError(
                f"{where} rejected the API key (HTTP {exc.status_code}): set a valid key in {' or '.join(KEY_VARS)}"
            )
        if exc.status_code == 404:
            return ModelError(
                f"{where} has no model {self.model!r} or no chat endpoint there (HTTP 404): {detail}; "
                "check --llm openai:MODEL and --base-url (usually ending in /v1)"
            )
        return ModelError(f"{where} refused the request (HTTP {exc.status_code}): {detail}")

    def _redact(self, text: str) -> str:
        return text.replace(self._api_key, "***") if self._api_key else text


def _error_text(exc: openai.APIError) -> str:
    body = exc.body
    if isinstance(body, Mapping):
        inner = body.get("error", body)
        if isinstance(inner, Mapping) and inner.get("message"):
            return str(inner["message"])
        return json.dumps(body, default=str)
    return exc.message


def _short(exc: BaseException) -> str:
    if isinstance(exc, RecursionError):
        return "JSON nested too deeply"
    return " ".join(str(exc).split())[:120] or type(exc).__name__


def _connection_cause(exc: openai.APIConnectionError) -> str:
    """What the transport said: refused, name not resolved, connection closed mid-answer..."""
    cause = exc.__cause__
    text = " ".join(str(cause).split()) if cause is not None else ""
    if isinstance(cause, httpx2.RemoteProtocolError):
        return f"the server closed the connection mid-answer: {text[:120]}"
    if isinstance(cause, httpx2.ConnectError):
        return f"connection failed: {text[:120] or 'refused'}"
    return text[:160] or "connection refused or name not resolved"


def _count(value: Any) -> int:
    return value if isinstance(value, int) and not isinstance(value, bool) and value >= 0 else 0


def _strict_compatible(schema: Mapping[str, Any]) -> bool:
    """Whether OpenAI's strict mode accepts the schema: closed objects whose properties are all required."""
    if schema.get("type") == "object" or "properties" in schema:
        properties = schema.get("properties", {})
        if schema.get("additionalProperties") is not False or set(schema.get("required", ())) != set(properties):
            return False
        if not all(_strict_compatible(sub) for sub in properties.values()):
            return False
    if "items" in schema and not _strict_compatible(schema["items"]):
        return False
    return not any(key in schema for key in ("minItems", "maxItems", "minLength", "maxLength", "minimum", "maximum"))
