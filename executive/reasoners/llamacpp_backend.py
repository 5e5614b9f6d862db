"""The ``llamacpp`` reasoner backend: llama.cpp in-process through ``xllamacpp``, no server to run.

The user gives a GGUF model file (and, for a vision model such as Qwen3-VL, its ``mmproj`` GGUF
so best-view images can be judged in ``verify``). Prompts and answer parsing are those of the
OpenAI backend (``ChatReasoner``): xllamacpp serves the same chat-completions format from
Python, and its JSON-schema-constrained decoding (LLGuidance) makes every answer match the
tightened answer schema, written as compact JSON. The deadline is checked at every streamed
token and stops generation when it passes (prompt evaluation itself cannot be interrupted).
Generation releases the GIL, so the executive's ticks go on while a call runs in its worker
thread.

xllamacpp also opens its HTTP endpoint; it is bound to 127.0.0.1 on a free port and unused here.

Known xllamacpp pitfall: after a streamed request whose grammar fails to compile (LLGuidance
rejects e.g. ``oneOf``; the request then runs unconstrained, with only a log line), destroying
any ``xllamacpp.Server`` in the process hangs. The answer schemas of ``prompts`` avoid such
constructs, and the tests check that the grammar is applied (compact answers).
"""

from __future__ import annotations

import ctypes
import logging
import threading
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from executive.reasoners.backends import BackendConfigError
from executive.reasoners.openai_backend import ChatParams, ChatReasoner, DeadlineError
from executive.reasoners.protocol import ReasonerError

_LOG = logging.getLogger(__name__)

INSTALL_HINT = "pip install 'vlnav[llm]' (xllamacpp; CUDA wheels: see docs/reasoner-backends.md)"


@dataclass(frozen=True)
class LlamaCppParams:
    """Model-loading parameters of the in-process llama.cpp backend.

    Attributes:
        n_ctx: context window (tokens); prompts are a few hundred to ~2000 tokens.
        n_threads: CPU threads for generation and prompt evaluation (count; -1: llama.cpp chooses).
        n_gpu_layers: layers offloaded to the GPU (count; -1: all that fit; 0: CPU only; ignored by
            CPU-only wheels).
        n_batch: prompt-evaluation batch (tokens).
        verbosity: llama.cpp log level (-1: quiet ... 3: debug); its logs go to stderr.
        structured_output: ``llguidance`` (the answer schema as an LLGuidance grammar with compact
            JSON layout: fewer tokens) or ``json_schema`` (``response_format``); it overrides
            ``chat.structured_output``, since constrained decoding is always available in-process.
        chat: generation and prompt parameters (images are sent only with an mmproj).
    """

    n_ctx: int = 4096
    n_threads: int = -1
    n_gpu_layers: int = -1
    n_batch: int = 512
    verbosity: int = -1
    structured_output: Literal["llguidance", "json_schema"] = "llguidance"
    chat: ChatParams = field(default_factory=ChatParams)


class InProcessTransport:
    """Runs chat-completions requests on an ``xllamacpp.Server`` in this process.

    Args:
        server: the loaded xllamacpp server.
        endpoint: a name for messages (``"llama.cpp in-process (model.gguf)"``).
    """

    def __init__(self, server: Any, endpoint: str) -> None:
        self._server = server
        self.endpoint = endpoint

    def complete(self, body: dict[str, Any], timeout_s: float) -> dict[str, Any]:
        """Stream the answer for ``body``, stopping at the deadline; an OpenAI-shaped response.

        Raises:
            DeadlineError: the deadline passed (generation is stopped).
            ReasonerError: llama.cpp rejected the request or reported an error.
        """
        deadline = time.monotonic() + timeout_s
        pieces: list[str] = []
        state: dict[str, Any] = {"finish_reason": None, "error": None, "late": False}

        def on_chunk(chunk: Any) -> bool:
            if isinstance(chunk, dict) and "error" in chunk:
                state["error"] = chunk["error"]
                return True
            for choice in chunk.get("choices", []) if isinstance(chunk, dict) else []:
                content = (choice.get("delta") or {}).get("content")
                if content:
                    pieces.append(content)
                if choice.get("finish_reason"):
                    state["finish_reason"] = choice["finish_reason"]
            if time.monotonic() > deadline:
                state["late"] = True
                return True  # stops generation
            return False

        try:
            self._server.handle_chat_completions({**body, "stream": True}, on_chunk)
        except (ValueError, RuntimeError) as error:
            raise ReasonerError(f"{self.endpoint} rejected the request: {error}") from error
        if state["error"] is not None:
            raise ReasonerError(f"{self.endpoint} reported an error: {state['error']}")
        if state["late"] or time.monotonic() > deadline:
            raise DeadlineError(f"no answer from {self.endpoint} within {timeout_s:.2f} s")
        message = {"role": "assistant", "content": "".join(pieces)}
        return {"choices": [{"index": 0, "message": message, "finish_reason": state["finish_reason"]}]}


class LlamaCppReasoner(ChatReasoner):
    """The ``llamacpp`` backend: a ``ChatReasoner`` over a GGUF model loaded in this process.

    Loading takes from under a second (135M) to tens of seconds (8B); do it in ``setup``, not in a
    tick.

    Args:
        model_path: the GGUF model file.
        mmproj_path: the model's multimodal projector GGUF (vision models), or None (text only:
            ``verify`` judges captions).
        timeout_s: deadline of one call (seconds).
        params: model-loading and chat parameters.

    Raises:
        BackendConfigError: a file is missing, xllamacpp is not installed, or llama.cpp cannot
            load the model.
    """

    def __init__(
        self,
        model_path: str | Path,
        mmproj_path: str | Path | None = None,
        timeout_s: float = 120.0,
        params: LlamaCppParams | None = None,
    ) -> None:
        self.llama_params = params or LlamaCppParams()
        self.model_path = _existing(model_path, "GGUF model", "model_path / $VLNAV_LLAMACPP_MODEL")
        self.mmproj_path = (
            None
            if mmproj_path is None
            else _existing(mmproj_path, "mmproj GGUF", "mmproj_path / $VLNAV_LLAMACPP_MMPROJ")
        )
        # The server enforces the schema itself; images need the projector.
        chat = replace(
            self.llama_params.chat,
            structured_output=self.llama_params.structured_output,
            send_images=self.llama_params.chat.send_images and self.mmproj_path is not None,
        )
        self._server = _load(self.model_path, self.mmproj_path, self.llama_params)
        self._close_lock = threading.Lock()
        transport = InProcessTransport(self._server, f"llama.cpp in-process ({self.model_path.name})")
        super().__init__(transport, self.model_path.stem, timeout_s, chat)

    def close(self) -> None:
        """Detach the model (later calls fail with ``ReasonerError``).

        The server is deliberately never destroyed: xllamacpp's ``Server`` destructor can block
        forever while holding the GIL (seen with 2026.10 after an abandoned streamed generation),
        which would freeze the whole process. Its memory is returned when the process exits.
        """
        with self._close_lock:
            server, self._server = self._server, None
            self.transport = _ClosedTransport(self.transport.endpoint)
        if server is not None:
            _RETIRED_SERVERS.append(server)
            ctypes.pythonapi.Py_IncRef(ctypes.py_object(server))  # survives interpreter teardown too


_RETIRED_SERVERS: list[Any] = []
"""Closed servers, kept alive on purpose (see :meth:`LlamaCppReasoner.close`)."""


class _ClosedTransport:
    def __init__(self, endpoint: str) -> None:
        self.endpoint = endpoint

    def complete(self, body: dict[str, Any], timeout_s: float) -> dict[str, Any]:
        raise ReasonerError(f"{self.endpoint} was closed")


def _existing(path: str | Path, what: str, option: str) -> Path:
    resolved = Path(path).expanduser()
    if not resolved.is_file():
        raise BackendConfigError(f"{what} file not found: {resolved} (set {option})")
    return resolved


def _load(model_path: Path, mmproj_path: Path | None, params: LlamaCppParams) -> Any:
    try:
        import xllamacpp
    except ImportError as error:
        raise BackendConfigError(f"the llamacpp reasoner needs xllamacpp: {INSTALL_HINT}") from error
    common = xllamacpp.CommonParams()
    common.model.path = str(model_path)
    if mmproj_path is not None:
        common.mmproj.path = str(mmproj_path)
    common.n_ctx = params.n_ctx
    common.n_batch = params.n_batch
    common.n_parallel = 1  # the planner asks one question at a time
    common.n_gpu_layers = params.n_gpu_layers
    common.cpuparams.n_threads = params.n_threads
    common.cpuparams_batch.n_threads = params.n_threads
    common.verbosity = params.verbosity
    common.hostnames = ["127.0.0.1"]  # its unused HTTP endpoint stays on loopback
    common.port = 0
    start = time.monotonic()
    try:
        server = xllamacpp.Server(common)
    except (RuntimeError, ValueError) as error:
        raise BackendConfigError(f"llama.cpp could not load {model_path}: {error}") from error
    _LOG.info("loaded %s in %.1f s", model_path.name, time.monotonic() - start)
    return server
