"""The openai backend over real HTTP against a local scripted OpenAI-compatible server."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from llm_server import ChatServer, Reply, closed_port_url
from scaleplan.errors import MissingAPIKeyError, ModelError, ModelUnreachableError
from scaleplan.llm import AskStatus, CallLog, ModelRequest, ask, make_model, thaw
from scaleplan.llm.openai_backend import OpenAIChatModel, OutputMode

SCHEMA = {
    "type": "object",
    "required": ["objects"],
    "additionalProperties": False,
    "properties": {"objects": {"type": "array", "minItems": 1, "items": {"type": "string"}}},
}
SCENE = ("Apple", "Fridge", "LightSwitch")
KEY = "sk-test-SECRET-4711"


def request() -> ModelRequest:
    return ModelRequest.chat("You plan.", "Which objects?", schema=SCHEMA, schema_name="relevant_objects")


def in_scene(answer: Any) -> list[str]:
    return [f"object {name!r} is not in the scene" for name in answer["objects"] if name not in SCENE]


@pytest.fixture
def backend() -> Iterator[Any]:
    made: list[OpenAIChatModel] = []

    def make(server: ChatServer, **options: Any) -> OpenAIChatModel:
        options.setdefault("timeout_s", 5.0)
        options.setdefault("backoff_s", 0.01)
        model = OpenAIChatModel("test-model", base_url=server.url, api_key=KEY, **options)
        made.append(model)
        return model

    yield make
    for model in made:
        model.close()


def test_good_answer_with_json_schema(backend: Any) -> None:
    with ChatServer([Reply.json({"objects": ["Apple"]})]) as server:
        answer = backend(server).complete(request())
    assert thaw(answer.value) == {"objects": ["Apple"]}
    assert (answer.prompt_tokens, answer.completion_tokens) == (11, 7)
    assert (answer.backend, answer.model, answer.from_cache) == ("openai", "test-model", False)
    assert answer.latency_s >= 0
    sent = server.received[0]
    assert sent.body["response_format"]["type"] == "json_schema"
    assert sent.body["response_format"]["json_schema"]["name"] == "relevant_objects"
    assert sent.body["response_format"]["json_schema"]["schema"] == SCHEMA
    assert sent.body["messages"] == [
        {"role": "system", "content": "You plan."},
        {"role": "user", "content": "Which objects?"},
    ]
    assert sent.body["temperature"] == 0.0 and sent.body["seed"] == 0
    assert sent.headers["authorization"] == f"Bearer {KEY}"


def test_junk_then_repaired(backend: Any) -> None:
    log = CallLog()
    with ChatServer([Reply.text("I think the apple, mostly."), Reply.json({"objects": ["Apple"]})]) as server:
        result = ask(backend(server), request(), in_scene, stage="propose", log=log)
    assert result.status is AskStatus.REPAIRED
    assert result.first_errors == ("the answer holds no JSON object",)
    repair = server.received[1].body["messages"]
    assert repair[-2] == {"role": "assistant", "content": "I think the apple, mostly."}
    assert "the answer holds no JSON object" in repair[-1]["content"]
    assert [r.attempt for r in log] == [0, 1]


def test_truncated_json_names_max_tokens(backend: Any) -> None:
    with ChatServer([Reply.text('{"objects": ["Apple", "Fri', finish_reason="length")] * 2) as server:
        result = ask(backend(server), request(), in_scene, stage="propose")
    assert result.status is AskStatus.FAILED
    assert "cut off" in result.errors[0] and "max_tokens=1024" in result.errors[0]
    assert "stage propose" in result.message()


def test_hallucinated_object_is_repaired(backend: Any) -> None:
    replies = [Reply.json({"objects": ["Apple", "Banana"]}), Reply.json({"objects": ["Apple"]})]
    with ChatServer(replies) as server:
        result = ask(backend(server), request(), in_scene, stage="propose")
    assert result.status is AskStatus.REPAIRED
    assert thaw(result.value) == {"objects": ["Apple"]}
    assert "object 'Banana' is not in the scene" in server.received[1].body["messages"][-1]["content"]


def test_persistent_hallucination_is_a_failure_result(backend: Any) -> None:
    with ChatServer([Reply.json({"objects": ["Banana"]})] * 2) as server:
        result = ask(backend(server), request(), in_scene, stage="decompose")
    assert result.status is AskStatus.FAILED and not result.ok
    assert result.errors == ("object 'Banana' is not in the scene",)
    assert result.stage == "decompose" and len(server.received) == 2
    with pytest.raises(ModelError, match=r"stage decompose.*Banana"):
        result.unwrap()


def test_off_schema_answer_is_repaired(backend: Any) -> None:
    with ChatServer([Reply.json({"objects": []}), Reply.json({"objects": ["Fridge"]})]) as server:
        result = ask(backend(server), request(), in_scene, stage="propose")
    assert result.status is AskStatus.REPAIRED
    assert result.first_errors == ("$.objects: must have at least 1 item(s), got 0",)


@pytest.mark.parametrize("status", [429, 500, 503])
def test_retry_then_success(backend: Any, status: int) -> None:
    replies = [Reply.failure(status, "busy", Retry_After="0"), Reply.json({"objects": ["Apple"]})]
    with ChatServer(replies) as server:
        answer = backend(server).complete(request())
    assert thaw(answer.value) == {"objects": ["Apple"]}
    assert len(server.received) == 2


def test_backoff_grows_exponentially(backend: Any) -> None:
    waits: list[float] = []
    with ChatServer([Reply.failure(500)] * 3 + [Reply.json({"objects": ["Apple"]})]) as server:
        backend(server, backoff_s=0.5, sleep=waits.append).complete(request())
    assert waits == [0.5, 1.0, 2.0]


def test_keeps_failing_is_unreachable(backend: Any) -> None:
    server = ChatServer([Reply.failure(503, "overloaded")] * 10)
    with server, pytest.raises(ModelUnreachableError, match=r"kept answering HTTP 503: overloaded \(3 tries\)"):
        backend(server, max_retries=2).complete(request())
    assert len(server.received) == 3


def test_long_retry_after_is_not_waited_for(backend: Any) -> None:
    server = ChatServer([Reply.failure(429, "slow down", Retry_After="3600")] * 5)
    with server, pytest.raises(ModelUnreachableError, match="429"):
        backend(server).complete(request())
    assert len(server.received) == 1


def test_hang_past_timeout(backend: Any) -> None:
    """The timeout is for the whole call: a request that used it all up leaves no time for a retry."""
    server = ChatServer([Reply.hang(5.0)] * 5)
    with server, pytest.raises(ModelUnreachableError, match=r"within 0.5 s"):
        backend(server, timeout_s=0.5, max_retries=1).complete(request())
    assert len(server.received) == 1


def test_server_down_is_unreachable() -> None:
    model = OpenAIChatModel("m", base_url=closed_port_url(), api_key=KEY, backoff_s=0.01, max_retries=2)
    with model, pytest.raises(ModelUnreachableError, match=r"cannot be reached.*\(3 tries\).*--base-url"):
        model.complete(request())


def _reject_response_format(body: dict[str, Any]) -> Reply:
    if "response_format" in body:
        kind = body["response_format"]["type"]
        return Reply.failure(400, f"response_format type {kind!r} is not supported by this server")
    return Reply.text('Here you go: {"objects": ["Apple"]}')


def test_server_rejecting_response_format_falls_back_to_text(backend: Any) -> None:
    with ChatServer(_reject_response_format) as server:
        model = backend(server)
        first = model.complete(request())
        second = model.complete(request())
    assert thaw(first.value) == thaw(second.value) == {"objects": ["Apple"]}
    assert model.mode is OutputMode.TEXT
    kinds = [r.body.get("response_format", {}).get("type") for r in server.received]
    assert kinds == ["json_schema", "json_object", None, None]  # the fallback is remembered
    assert '"objects"' in server.received[2].body["messages"][-1]["content"]  # the schema is in the prompt


def test_server_with_json_mode_only(backend: Any) -> None:
    def json_mode_only(body: dict[str, Any]) -> Reply:
        if body.get("response_format", {}).get("type") == "json_schema":
            return Reply.failure(400, "Unknown field: json_schema")
        return Reply.json({"objects": ["Fridge"]})

    with ChatServer(json_mode_only) as server:
        model = backend(server)
        assert thaw(model.complete(request()).value) == {"objects": ["Fridge"]}
    assert model.mode is OutputMode.JSON_OBJECT


def test_other_bad_request_is_a_model_error(backend: Any) -> None:
    server = ChatServer([Reply.failure(400, "context length exceeded")])
    with server, pytest.raises(ModelError, match=r"HTTP 400.*context length exceeded"):
        backend(server).complete(request())
    assert len(server.received) == 1


def test_rejected_key_never_shows_the_key(backend: Any) -> None:
    server = ChatServer([Reply.failure(401, f"Incorrect API key provided: {KEY}")])
    with server, pytest.raises(MissingAPIKeyError) as caught:
        backend(server).complete(request())
    assert "SCALEPLAN_API_KEY" in str(caught.value)
    assert KEY not in str(caught.value) and KEY not in repr(caught.value)


def test_echoed_key_is_redacted_from_errors(backend: Any) -> None:
    with ChatServer([Reply.failure(400, f"bad request from {KEY}")]) as server, pytest.raises(ModelError) as caught:
        backend(server).complete(request())
    assert KEY not in str(caught.value) and "***" in str(caught.value)


def test_max_completion_tokens_fallback(backend: Any) -> None:
    def reasoning_server(body: dict[str, Any]) -> Reply:
        if "max_tokens" in body:
            return Reply.failure(400, "Unsupported parameter: 'max_tokens'. Use 'max_completion_tokens' instead.")
        return Reply.json({"objects": ["Apple"]})

    with ChatServer(reasoning_server) as server:
        backend(server).complete(request())
    assert server.received[-1].body["max_completion_tokens"] == 1024


def test_local_server_without_key_gets_a_placeholder(tmp_path: Any) -> None:
    with ChatServer([Reply.json({"objects": ["Apple"]})]) as server:
        model = make_model("openai:local", base_url=server.url, env={}, cache_path=tmp_path / "c.sqlite")
        assert thaw(model.complete(request()).value) == {"objects": ["Apple"]}
    assert server.received[0].headers["authorization"] == "Bearer not-needed"


def test_missing_key_for_openai_says_what_to_set() -> None:
    with pytest.raises(MissingAPIKeyError, match="SCALEPLAN_API_KEY or OPENAI_API_KEY"):
        make_model("openai:gpt-4o-mini", env={})


def test_base_url_and_key_from_environment(tmp_path: Any) -> None:
    with ChatServer([Reply.json({"objects": ["Apple"]})]) as server:
        env = {"SCALEPLAN_BASE_URL": server.url, "SCALEPLAN_API_KEY": KEY}
        model = make_model("openai:m", env=env, no_cache=True)
        model.complete(request())
    assert server.received[0].headers["authorization"] == f"Bearer {KEY}"
    assert KEY not in repr(model)


@pytest.mark.parametrize(
    "reply",
    [
        Reply(raw=b"<html><body>Welcome to nginx</body></html>"),
        Reply(raw=b'{"status": "ok"}', raw_type="application/json"),
        Reply(raw=b'{"choices": "none"}', raw_type="application/json"),
    ],
)
def test_not_a_chat_endpoint(backend: Any, reply: Reply) -> None:
    server = ChatServer([reply])
    with server, pytest.raises(ModelError, match="did not answer like an OpenAI chat-completions endpoint"):
        backend(server).complete(request())


def test_wrong_path_is_a_404_model_error(backend: Any) -> None:
    with ChatServer([]) as server:
        model = OpenAIChatModel("m", base_url=server.url.removesuffix("/v1") + "/api", api_key=KEY, max_retries=0)
        with model, pytest.raises(ModelError, match=r"HTTP 404.*--base-url"):
            model.complete(request())


def test_refusal_is_a_parse_error_that_gets_repaired(backend: Any) -> None:
    with ChatServer([Reply.refusal("I cannot help with that"), Reply.json({"objects": ["Apple"]})]) as server:
        result = ask(backend(server), request(), in_scene, stage="propose")
    assert result.status is AskStatus.REPAIRED
    assert result.first_errors == ("the model refused: I cannot help with that",)
