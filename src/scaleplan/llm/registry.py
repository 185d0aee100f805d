"""Model backends by name, chosen with a spec string (``--llm``).

=====================  ====================================================
spec                   backend
=====================  ====================================================
``offline``            no model (the default; stages run their offline code)
``scripted:FILE``      answers from a JSON / JSONL script (tests, demos)
``openai:MODEL``       any OpenAI-compatible server; ``--base-url`` or
                       ``$SCALEPLAN_BASE_URL``, key from ``$SCALEPLAN_API_KEY``
                       or ``$OPENAI_API_KEY``
=====================  ====================================================

>>> make_model("offline").identity
ModelIdentity(backend='offline', model='none', endpoint='')
>>> sorted(BACKENDS)
['offline', 'openai', 'scripted']
>>> make_model("openai:llama3", base_url="http://127.0.0.1:9/v1", no_cache=True, env={}).identity.model
'llama3'
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

from scaleplan.errors import InputError
from scaleplan.llm.cache import CACHE_VAR, CachedModel, ResponseCache
from scaleplan.llm.openai_backend import (
    BASE_URL_VAR,
    DEFAULT_TIMEOUT_S,
    KEY_VARS,
    OPENAI_BASE_URL,
    OpenAIChatModel,
    check_base_url,
    resolve_api_key,
)
from scaleplan.llm.protocol import ChatModel
from scaleplan.llm.scripted import OfflineModel, ScriptedModel

DEFAULT_SPEC = "offline"
DEFAULT_RETRIES = 3


@dataclass(frozen=True)
class BackendOptions:
    """Everything a backend factory may use besides the part of the spec after the colon."""

    base_url: str | None = None
    timeout_s: float = DEFAULT_TIMEOUT_S
    max_retries: int = DEFAULT_RETRIES
    backoff_s: float = 1.0
    env: Mapping[str, str] | None = None  # None: the process environment


BackendFactory = Callable[[str, BackendOptions], ChatModel]


def _offline(argument: str, options: BackendOptions) -> ChatModel:
    if argument:
        raise InputError(f"the offline backend takes no argument, got 'offline:{argument}'; use --llm offline")
    return OfflineModel()


def _scripted(argument: str, options: BackendOptions) -> ChatModel:
    if not argument:
        raise InputError("the scripted backend needs a file: --llm scripted:answers.json")
    return ScriptedModel.from_file(argument)


def _openai(argument: str, options: BackendOptions) -> ChatModel:
    if not argument:
        raise InputError("the openai backend needs a model name: --llm openai:MODEL (e.g. openai:gpt-4o-mini)")
    env = os.environ if options.env is None else options.env
    base_url = check_base_url(options.base_url or env.get(BASE_URL_VAR) or OPENAI_BASE_URL)
    return OpenAIChatModel(
        argument,
        base_url=base_url,
        api_key=resolve_api_key(base_url, env),
        timeout_s=options.timeout_s,
        max_retries=options.max_retries,
        backoff_s=options.backoff_s,
    )


BACKENDS: dict[str, BackendFactory] = {
    "offline": _offline,
    "scripted": _scripted,
    "openai": _openai,
}

CACHED_BACKENDS = frozenset({"openai"})
"""Backends whose answers go through the response cache (scripts are cheap and order-dependent)."""


def make_model(
    spec: str = DEFAULT_SPEC,
    *,
    base_url: str | None = None,
    timeout_s: float = DEFAULT_TIMEOUT_S,
    max_retries: int = DEFAULT_RETRIES,
    backoff_s: float = 1.0,
    no_cache: bool = False,
    cache_path: str | Path | None = None,
    env: Mapping[str, str] | None = None,
) -> ChatModel:
    """The model a spec names (``offline``, ``scripted:FILE``, ``openai:MODEL``), cached where it pays.

    Does no I/O: servers are contacted and the cache file opened on the first call.
    """
    name, _, argument = spec.partition(":")
    factory = BACKENDS.get(name)
    if factory is None:
        raise InputError(f"unknown model backend {name!r} in --llm {spec!r}; choose from {', '.join(sorted(BACKENDS))}")
    options = BackendOptions(base_url, timeout_s, max_retries, backoff_s, env)
    try:
        model = factory(argument, options)
    except ValueError as exc:
        raise InputError(f"--llm {spec!r}: {exc}") from None
    if name in CACHED_BACKENDS and not no_cache:
        return CachedModel(model, ResponseCache(cache_path))
    return model


def add_model_arguments(parser: argparse.ArgumentParser) -> None:
    """The model flags of ``bench``: --llm, --base-url, --llm-timeout, --no-cache (``plan`` has its own, no timeout)."""
    group = parser.add_argument_group("language model")
    group.add_argument(
        "--llm",
        default=DEFAULT_SPEC,
        metavar="SPEC",
        help="offline (default: no model), openai:MODEL (any OpenAI-compatible server) or scripted:FILE",
    )
    group.add_argument(
        "--base-url",
        metavar="URL",
        help=f"OpenAI-compatible endpoint, e.g. http://localhost:11434/v1 (default: ${BASE_URL_VAR} or OpenAI)",
    )
    group.add_argument(
        "--llm-timeout",
        type=float,
        default=DEFAULT_TIMEOUT_S,
        metavar="SECONDS",
        help=f"seconds one model call may take in all, retries included, however the server behaves (default "
             f"{DEFAULT_TIMEOUT_S:g}; connecting gives up after 5 s); keys come from {' or '.join(KEY_VARS)}",
    )
    group.add_argument(
        "--no-cache",
        action="store_true",
        help=f"neither read nor write the response cache (${CACHE_VAR}, default ~/.cache/scaleplan/responses.sqlite)",
    )


def model_from_args(args: argparse.Namespace) -> ChatModel:
    """The model the flags of :func:`add_model_arguments` describe."""
    return make_model(args.llm, base_url=args.base_url, timeout_s=args.llm_timeout, no_cache=args.no_cache)
