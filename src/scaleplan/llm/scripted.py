"""Backends without a language model: ``offline`` (answers nothing) and ``scripted`` (answers from a script).

A script is a list of answers given in order, or a mapping from schema name to the
list of answers for that schema (each stage has its own schema name, so a script can
answer several stages independently of call order), or a function of the request. A
string answer is raw model text (parsed like a real model's, so junk can be scripted);
any other value is the JSON answer itself.

>>> from scaleplan.llm.protocol import ModelRequest, thaw
>>> request = ModelRequest.chat("s", "u", schema={"type": "object"}, schema_name="propose")
>>> model = ScriptedModel({"propose": [{"actions": []}, "not json"]})
>>> thaw(model.complete(request).value)
{'actions': []}
>>> model.complete(request).parse_error
'the answer holds no JSON object'
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from scaleplan.errors import ModelError
from scaleplan.files import MB, read_text
from scaleplan.llm.protocol import JSON, ModelAnswer, ModelIdentity, ModelRequest
from scaleplan.llm.schema import NoJSONError, extract_json, root_type

Script = Sequence[JSON] | Mapping[str, Sequence[JSON]] | Callable[[ModelRequest], JSON]


MAX_SCRIPT_BYTES = 16 * MB


class OfflineModel:
    """The default backend: there is no model, and asking it is a bug in the caller."""

    @property
    def identity(self) -> ModelIdentity:
        return ModelIdentity("offline", "none")

    def __repr__(self) -> str:
        return "OfflineModel()"

    def complete(self, request: ModelRequest) -> ModelAnswer:
        raise ModelError(
            f"the offline reasoner needs no model, but a stage asked one ({request.schema_name!r}); "
            "use the stage's offline implementation, or choose a model with --llm openai:MODEL or scripted:FILE"
        )


class ScriptedModel:
    """Answers from a script, for tests and demos (see the module docstring for the shapes)."""

    def __init__(self, script: Script, *, name: str = "script") -> None:
        if (not callable(script) and not isinstance(script, Mapping | Sequence)) or isinstance(script, str):
            raise ValueError("a script is a list of answers, a mapping schema name -> answers, or a function")
        self.name = name
        self._script = script
        self._used: dict[str, int] = {}
        self._lock = threading.Lock()
        self.requests: list[ModelRequest] = []

    def __repr__(self) -> str:
        return f"ScriptedModel(name={self.name!r})"

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        del state["_lock"]
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._lock = threading.Lock()

    @classmethod
    def from_file(cls, path: str | Path) -> ScriptedModel:
        """A script from a JSON file (list, or object of lists) or a JSONL file (one answer a line)."""
        path = Path(path)
        try:
            text = read_text(path, limit=MAX_SCRIPT_BYTES)
        except OSError as exc:
            raise ModelError(f"cannot read the model script {path}: {exc.strerror}; check scripted:FILE") from None
        except UnicodeDecodeError:
            raise ModelError(f"cannot read the model script {path}: not UTF-8 text; a script is JSON or JSONL"
                             ) from None
        try:
            script: Any = json.loads(text)
        except RecursionError:
            raise ModelError(f"{path}: JSON nested too deeply to be a model script") from None
        except json.JSONDecodeError:
            script = []
            for number, line in enumerate(text.splitlines(), start=1):
                if not line.strip():
                    continue
                try:
                    script.append(json.loads(line))
                except json.JSONDecodeError as exc:
                    raise ModelError(f"{path}:{number}: not JSON ({exc.msg}); a script is JSON or JSONL") from None
                except RecursionError:
                    raise ModelError(f"{path}:{number}: JSON nested too deeply to be a model answer") from None
        if isinstance(script, Mapping):
            bad = sorted(k for k, v in script.items() if not isinstance(v, list))
            if bad:
                raise ModelError(f"{path}: answers for schema(s) {', '.join(bad)} must be lists of answers")
        elif not isinstance(script, list):
            raise ModelError(f"{path}: a script is a JSON list of answers or an object of lists, not a single value")
        return cls(script, name=path.name)

    @property
    def identity(self) -> ModelIdentity:
        return ModelIdentity("scripted", self.name)

    def complete(self, request: ModelRequest) -> ModelAnswer:
        with self._lock:
            self.requests.append(request)
            scripted = self._next(request)
        if isinstance(scripted, str):
            text = scripted
            try:
                value, error = extract_json(text, root=root_type(request.schema)), ""
            except NoJSONError as exc:
                value, error = None, str(exc)
        else:
            text, value, error = json.dumps(scripted, sort_keys=True), scripted, ""
        return ModelAnswer(value=value, text=text, backend="scripted", model=self.name, parse_error=error)

    def _next(self, request: ModelRequest) -> JSON:
        if callable(self._script):
            return self._script(request)
        if isinstance(self._script, Mapping):
            key = request.schema_name
            answers = self._script.get(key)
            if answers is None:
                known = ", ".join(sorted(self._script)) or "none"
                raise ModelError(f"script {self.name!r} has no answers for schema {key!r} (it has: {known})")
        else:
            key, answers = "", self._script
        index = self._used.get(key, 0)
        if index >= len(answers):
            what = f" for schema {key!r}" if key else ""
            raise ModelError(f"script {self.name!r} has no answer left{what}: all {len(answers)} were used")
        self._used[key] = index + 1
        return answers[index]
