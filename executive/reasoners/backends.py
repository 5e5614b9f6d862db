"""``make_reasoner``: build a reasoner backend by name from options and environment variables.

Kinds: ``embedded`` (default, offline), ``openai`` (an OpenAI-compatible endpoint), ``llamacpp``
(in-process llama.cpp). Options not given fall back to environment variables, so a CLI or a
mission file only names the kind:

==========================  =====================================  =========================
option                      environment variable                   kinds
==========================  =====================================  =========================
``base_url`` (required)     ``VLNAV_OPENAI_BASE_URL``              openai
``model`` (required)        ``VLNAV_OPENAI_MODEL``                 openai
``api_key``                 ``VLNAV_OPENAI_API_KEY``               openai
``model_path`` (required)   ``VLNAV_LLAMACPP_MODEL``               llamacpp
``mmproj_path``             ``VLNAV_LLAMACPP_MMPROJ``              llamacpp
``timeout_s``               ``VLNAV_REASONER_TIMEOUT_S``           openai, llamacpp
==========================  =====================================  =========================

Other options go to the backend's constructor (``params``, ``embedder``, ``knowledge``).
``params`` may be the backend's parameter dataclass or a mapping of its fields (nested mappings
for nested dataclasses), as read from a mission file: ``{"max_tokens": 512, "prompt":
{"max_objects": 20}}``; an unknown field or a value of the wrong type is an error naming it.
Backends are imported on demand: ``embedded`` loads MiniLM, ``llamacpp`` loads the GGUF.
"""

from __future__ import annotations

import dataclasses
import os
import types
import typing
from collections.abc import Callable, Mapping
from typing import Any, Literal

from executive.reasoners.protocol import Reasoner, ReasonerError

ReasonerKind = Literal["embedded", "openai", "llamacpp"]
KINDS: tuple[str, ...] = ("embedded", "openai", "llamacpp")
"""Backend names accepted by ``make_reasoner`` (and ``--reasoner``)."""

ENVIRONMENT = {
    "base_url": "VLNAV_OPENAI_BASE_URL",
    "model": "VLNAV_OPENAI_MODEL",
    "api_key": "VLNAV_OPENAI_API_KEY",
    "model_path": "VLNAV_LLAMACPP_MODEL",
    "mmproj_path": "VLNAV_LLAMACPP_MMPROJ",
    "timeout_s": "VLNAV_REASONER_TIMEOUT_S",
}
"""Option -> environment variable read when the option is not given."""

_OPTIONS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    # kind: (required options, optional options)
    "embedded": ((), ("embedder", "knowledge", "params")),
    "openai": (("base_url", "model"), ("api_key", "timeout_s", "params")),
    "llamacpp": (("model_path",), ("mmproj_path", "timeout_s", "params")),
}


class BackendConfigError(ReasonerError, ValueError):
    """A backend cannot be built: unknown kind, missing or unknown option, model file not found."""


def make_reasoner(kind: str, *, environ: Mapping[str, str] | None = None, **options: Any) -> Reasoner:
    """Build the reasoner backend ``kind``.

    Args:
        kind: ``embedded`` | ``openai`` | ``llamacpp``.
        environ: where unset options are looked up (default: ``os.environ``).
        **options: the backend's options (see the module table); None counts as not given.

    Returns:
        The backend, ready to answer.

    Raises:
        BackendConfigError: unknown kind, a required option given neither as an argument nor as
            its environment variable, an option the kind does not take, a bad ``timeout_s``, or
            (llamacpp) a missing model file.
    """
    if kind not in _OPTIONS:
        raise BackendConfigError(f"unknown reasoner backend {kind!r}; choose one of {', '.join(KINDS)}")
    required, optional = _OPTIONS[kind]
    unknown = sorted(set(options) - set(required) - set(optional))
    if unknown:
        accepted = ", ".join((*required, *optional)) or "none"
        raise BackendConfigError(
            f"reasoner {kind!r} takes no option(s) {', '.join(unknown)}; accepted: {accepted}"
        )
    env = os.environ if environ is None else environ
    resolved = {name: value for name, value in options.items() if value is not None}
    for name in (*required, *optional):
        variable = ENVIRONMENT.get(name)
        if name not in resolved and variable and env.get(variable):
            resolved[name] = env[variable]
    missing = [name for name in required if name not in resolved]
    if missing:
        wanted = ", ".join(f"{name} (or ${ENVIRONMENT[name]})" for name in missing)
        raise BackendConfigError(f"reasoner {kind!r} needs {wanted}")
    if "timeout_s" in resolved:
        resolved["timeout_s"] = _timeout(resolved["timeout_s"])
    return _BUILDERS[kind](resolved)


def _timeout(value: Any) -> float:
    try:
        timeout = float(value)
    except (TypeError, ValueError) as error:
        raise BackendConfigError(f"timeout_s must be a number of seconds, got {value!r}") from error
    if not timeout > 0:
        raise BackendConfigError(f"timeout_s must be > 0 seconds, got {value!r}")
    return timeout


def params_from_mapping(cls: type[Any], values: Mapping[str, Any], where: str = "params") -> Any:
    """Build the parameter dataclass ``cls`` from ``values``, nested dataclasses from nested mappings.

    Raises:
        BackendConfigError: an unknown field or a value of the wrong type, named by its path
            (``params.prompt.max_objects``).
    """
    hints = typing.get_type_hints(cls)
    names = {item.name for item in dataclasses.fields(cls)}
    unknown = sorted(set(values) - names)
    if unknown:
        raise BackendConfigError(
            f"{where}: unknown field(s) {', '.join(unknown)}; known: {', '.join(sorted(names))}"
        )
    built: dict[str, Any] = {}
    for name, value in values.items():
        hint = hints[name]
        path = f"{where}.{name}"
        if dataclasses.is_dataclass(hint) and isinstance(hint, type) and isinstance(value, Mapping):
            built[name] = params_from_mapping(hint, value, path)
        elif _matches(value, hint):
            built[name] = value
        else:
            raise BackendConfigError(f"{path}: {value!r} is not a valid {_type_name(hint)}")
    return cls(**built)


def _matches(value: Any, hint: Any) -> bool:
    """Whether ``value`` fits the annotation ``hint`` (the shapes parameter dataclasses use)."""
    origin = typing.get_origin(hint)
    if origin is typing.Union or origin is types.UnionType:
        return any(_matches(value, option) for option in typing.get_args(hint))
    if origin is Literal:
        return value in typing.get_args(hint)
    if hint is type(None):
        return value is None
    if hint is bool:
        return isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if hint is float:
        return isinstance(value, int | float) and not isinstance(value, bool)
    if hint is str:
        return isinstance(value, str)
    if origin is not None and isinstance(origin, type) and issubclass(origin, Mapping):
        return isinstance(value, Mapping)
    if isinstance(hint, type) and hint is not Any:
        return isinstance(value, hint)
    return True


def _type_name(hint: Any) -> str:
    return getattr(hint, "__name__", None) or str(hint).replace("typing.", "")


def _resolve_params(options: dict[str, Any], cls: type[Any]) -> dict[str, Any]:
    params = options.get("params")
    if isinstance(params, Mapping):
        return {**options, "params": params_from_mapping(cls, params)}
    if params is not None and not isinstance(params, cls):
        raise BackendConfigError(
            f"params must be a {cls.__name__} or a mapping of its fields, got {params!r}"
        )
    return options


def _embedded(options: dict[str, Any]) -> Reasoner:
    from executive.reasoners.embedded import EmbeddedReasoner, EmbeddedReasonerParams

    return EmbeddedReasoner(**_resolve_params(options, EmbeddedReasonerParams))


def _openai(options: dict[str, Any]) -> Reasoner:
    from executive.reasoners.openai_backend import ChatParams, OpenAIReasoner

    options = _resolve_params(options, ChatParams)
    try:
        return OpenAIReasoner(**options)
    except ValueError as error:  # a malformed base_url
        raise BackendConfigError(f"reasoner 'openai': {error}") from error


def _llamacpp(options: dict[str, Any]) -> Reasoner:
    from executive.reasoners.llamacpp_backend import LlamaCppParams, LlamaCppReasoner

    return LlamaCppReasoner(**_resolve_params(options, LlamaCppParams))


_BUILDERS: dict[str, Callable[[dict[str, Any]], Reasoner]] = {
    "embedded": _embedded,
    "openai": _openai,
    "llamacpp": _llamacpp,
}
