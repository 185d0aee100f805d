"""Ask a model, check the answer against its schema and the world, and repair once.

A stage calls :func:`ask` with its request and a ``check`` that lists what is wrong with
an answer in the world's terms ("object 'Banana' is not in the scene"). An answer that
fails either test gets ONE repair round: the answer and the exact errors go back as a new
user message. If that answer is still wrong the result is FAILED, naming the stage and
the errors; no exception. Transport errors (unreachable server, missing key) do raise:
they are not the answer's fault and another round would not help.

A stage may also pass ``hints``: points worth a second look that are NOT errors (an
offline reading of the instruction mentions something the answer leaves out; the model
may still be right). Hints are shown once: with the errors in the repair round, or, when
the first answer had no errors, in one review round ("return it unchanged if it is
right"). A reviewed answer is used only if it passes the checks; otherwise the first,
valid answer stands, also when the review call itself fails (``review_failure``). Hints
are never checked again and never make a result FAILED.

>>> from scaleplan.llm.scripted import ScriptedModel
>>> from scaleplan.llm.protocol import ModelRequest
>>> schema = {"type": "object", "required": ["object"], "properties": {"object": {"type": "string"}}}
>>> request = ModelRequest.chat("s", "Pick a fruit.", schema=schema)
>>> def in_scene(answer):
...     return [] if answer["object"] == "Apple" else [f"object {answer['object']!r} is not in the scene"]
>>> result = ask(ScriptedModel([{"object": "Banana"}, {"object": "Apple"}]), request, in_scene, stage="propose")
>>> result.status, result.value["object"], result.first_errors
(<AskStatus.REPAIRED: 'repaired'>, 'Apple', ("object 'Banana' is not in the scene",))
>>> def plum_said(answer):
...     return [] if answer["object"] == "Plum" else ["the instruction also mentions Plum"]
>>> result = ask(ScriptedModel([{"object": "Apple"}, {"object": "Plum"}]), request, hints=plum_said, stage="propose")
>>> result.status, result.value["object"], result.hints
(<AskStatus.REVIEWED: 'reviewed'>, 'Plum', ('the instruction also mentions Plum',))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum

from scaleplan.errors import InputError, ModelAnswerError, ModelError
from scaleplan.llm.calls import CallLog, CallRecord
from scaleplan.llm.protocol import JSON, ChatModel, Message, ModelAnswer, ModelRequest
from scaleplan.llm.schema import validate

Check = Callable[[JSON], list[str]]
"""Errors in an answer that already fits its schema; empty when it is usable."""

REPAIR_ROUNDS = 1


class AskStatus(Enum):
    OK = "ok"  # the first answer was good
    REPAIRED = "repaired"  # the first answer was wrong, the repaired one is good
    FAILED = "failed"  # still wrong after the repair round
    REVIEWED = "reviewed"  # the first answer was good but drew hints; the answer given after them is used


@dataclass(frozen=True)
class AskResult:
    """The outcome of :func:`ask`: the good answer, or the stage and errors of a failure."""

    stage: str
    status: AskStatus
    value: JSON
    errors: tuple[str, ...]  # what is still wrong (empty unless FAILED)
    first_errors: tuple[str, ...]  # what the repair round was asked to fix (empty if OK)
    answers: tuple[ModelAnswer, ...]
    hints: tuple[str, ...] = ()  # what the answer was asked to look at again (not errors; shown once)
    review_failure: str = ""  # why the review round got no answer (the first answer stands)

    def __post_init__(self) -> None:
        if (self.status is AskStatus.FAILED) != bool(self.errors):
            raise ValueError("a failed result has errors and only a failed one")
        repair = self.status in (AskStatus.REPAIRED, AskStatus.FAILED)
        if repair != bool(self.first_errors):
            raise ValueError("a repaired or failed result says what the repair round was asked to fix")
        if self.status is AskStatus.REVIEWED and not self.hints:
            raise ValueError("a reviewed result says which hints the review round showed")

    @property
    def ok(self) -> bool:
        return self.status is not AskStatus.FAILED

    def unwrap(self) -> JSON:
        """The answer, or a :class:`ModelAnswerError` naming the stage and the errors."""
        if not self.ok:
            raise ModelAnswerError(self.message())
        return self.value

    def message(self) -> str:
        if self.ok:
            return f"{self.stage}: {self.status.value}"
        return f"stage {self.stage}: the model's answer is still wrong after repair: " + "; ".join(self.errors)


def answer_errors(answer: ModelAnswer, request: ModelRequest, check: Check | None) -> list[str]:
    """Everything wrong with an answer: not JSON, off-schema, or (if it fits) wrong in the world."""
    if not answer.parsed:
        return [answer.parse_error]
    errors = validate(answer.value, request.schema)
    if errors or check is None:
        return errors
    try:
        return [str(e) for e in check(answer.value)]
    except (InputError, ValueError) as exc:  # a stage may reject the answer by failing to build its values
        return [str(exc)]


def repair_message(answer: ModelAnswer, errors: Sequence[str],
                   hints: Sequence[str] = ()) -> tuple[Message, Message]:
    """The two messages appended for the repair round: the model's answer, what is wrong with it, and hints.

    With hints and no errors this is the review round: the answer may come back unchanged.
    """
    hinted = "\n".join(f"- {h}" for h in hints)
    hint_text = (f"Please also look again at these points (hints from an offline reading of the instruction, "
                 f"not errors; follow them only where the instruction asks for it):\n{hinted}\n") if hints else ""
    if errors:
        listed = "\n".join(f"- {e}" for e in errors)
        text = (f"Your answer has these errors:\n{listed}\n{hint_text}"
                "Answer again with the complete corrected JSON only, following the same schema.")
    else:
        text = (f"Your answer is valid. {hint_text}"
                "If your answer already does what the instruction asks, return it unchanged; otherwise answer "
                "again with the complete corrected JSON only, following the same schema.")
    return Message("assistant", answer.text), Message("user", text)


def ask(
    model: ChatModel,
    request: ModelRequest,
    check: Check | None = None,
    *,
    stage: str,
    log: CallLog | None = None,
    hints: Check | None = None,
) -> AskResult:
    """Ask, validate, repair once (showing ``hints`` once); every call goes into ``log``."""
    answers: list[ModelAnswer] = []
    first_errors: list[str] = []
    shown: list[str] = []
    reviewed: ModelAnswer | None = None  # a valid first answer put up for review
    current = request
    for attempt in range(REPAIR_ROUNDS + 1):
        try:
            answer = _complete(model, current, stage, attempt, log)
        except ModelError as exc:
            if reviewed is None:
                raise
            # the review is optional: a valid answer is not lost because asking again failed (it is in the log)
            return AskResult(stage, AskStatus.OK, reviewed.value, (), (), tuple(answers), tuple(shown),
                             review_failure=str(exc))
        answers.append(answer)
        errors = answer_errors(answer, current, check)
        if log is not None:
            log.append(CallRecord.of(stage, attempt, current, answer, errors))
        if attempt == 0 and hints is not None and answer.parsed and not validate(answer.value, request.schema):
            shown = _hints_of(hints, answer.value)
        if not errors:
            if attempt == 0 and shown:
                reviewed = answer
            else:
                status = AskStatus.REVIEWED if reviewed is not None else \
                    AskStatus.OK if attempt == 0 else AskStatus.REPAIRED
                return AskResult(stage, status, answer.value, (), tuple(first_errors), tuple(answers), tuple(shown))
        elif reviewed is not None:  # the review made a good answer bad: keep the good one
            return AskResult(stage, AskStatus.OK, reviewed.value, (), (), tuple(answers), tuple(shown))
        if attempt == 0:
            first_errors = errors
        current = current.followed_by(repair_message(answer, errors, shown))
    return AskResult(stage, AskStatus.FAILED, None, tuple(errors), tuple(first_errors), tuple(answers), tuple(shown))


def _hints_of(hints: Check, value: JSON) -> list[str]:
    try:
        return [str(h) for h in hints(value)]
    except (InputError, ValueError):  # a hint that cannot be worked out is no hint
        return []


def _complete(model: ChatModel, request: ModelRequest, stage: str, attempt: int, log: CallLog | None) -> ModelAnswer:
    try:
        return model.complete(request)
    except ModelError as exc:
        if log is not None:
            identity = model.identity
            log.append(
                CallRecord(
                    stage=stage,
                    attempt=attempt,
                    backend=identity.backend,
                    model=identity.model,
                    schema_name=request.schema_name,
                    messages=request.messages,
                    text="",
                    value=None,
                    errors=(),
                    failure=str(exc),
                )
            )
        raise
