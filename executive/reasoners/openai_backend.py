"""The ``openai`` reasoner backend: any OpenAI-compatible chat endpoint (vLLM, Ollama, llama.cpp, hosted).

Meant for Qwen3-VL-8B as in the paper. Each ``Reasoner`` call is one ``POST
{base_url}/chat/completions`` built by ``prompts``: the task, the memory summary, the answer
format, and for ``verify`` the candidates' best-view images as base64 ``data:`` URLs. Structured
output asks the server to enforce the (tightened) answer JSON schema through ``response_format``
(``json_schema``); a server that rejects it is asked again without it, and the answer is then
parsed tolerantly (code fence, leading prose). Every failure, refused connection, deadline,
HTTP error, non-JSON, schema-invalid answer, raises ``ReasonerError`` with a clear message, so
the ``TaskPlanner`` re-asks or falls back to the embedded reasoner.

``ChatReasoner`` is the transport-independent half, shared with the in-process llama.cpp
backend (which speaks the same chat format without HTTP). HTTP uses only the standard library;
environment proxies are not used (the endpoint is usually on loopback or the LAN).
"""

from __future__ import annotations

import dataclasses
import http.client
import json
import logging
import threading
import time
import urllib.parse
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

from executive.plan import MemorySummary, Plan, SubtaskEvent, Target
from executive.reasoners import prompts
from executive.reasoners.prompts import AnswerParseError, ChatPrompt, PromptParams
from executive.reasoners.protocol import Candidate, ReasonerError, RoomLabel, Verification

_LOG = logging.getLogger(__name__)

StructuredOutput = Literal["json_schema", "llguidance", "json_object", "none"]

# Words in an error body that say the server cannot do the requested structured output.
_STRUCTURED_OUTPUT_WORDS = ("response_format", "json_schema", "json schema", "grammar", "structured")


@dataclass(frozen=True)
class ChatParams:
    """Generation and request parameters of a chat-model backend.

    Attributes:
        temperature: sampling temperature (unitless; 0 = greedy, reproducible plans).
        max_tokens: answer length limit (tokens); the tightened schema keeps answers well below it.
        seed: sampling seed sent to the server (None: server default).
        structured_output: ``json_schema`` (``response_format``: the server enforces the answer
            schema), ``llguidance`` (llama.cpp only: the schema as an LLGuidance ``grammar`` that
            also makes the JSON compact, about half the tokens), ``json_object`` (the server only
            guarantees JSON) or ``none`` (prompt only); the last two put the full schema in the
            prompt.
        downgrade_on_rejection: when the server rejects ``response_format``, ask again without it
            and keep it off for this backend's lifetime (bool).
        send_images: attach best-view images in ``verify`` (bool; False for text-only models).
        max_image_bytes: larger image files are not sent (bytes).
        max_response_bytes: a longer HTTP response is an error (bytes).
        extra_body: extra request fields, e.g. ``{"chat_template_kwargs": {"enable_thinking": False}}``
            for Qwen3 thinking models on vLLM.
        prompt: prompt sizes and answer-schema bounds.
    """

    temperature: float = 0.0
    max_tokens: int = 1024
    seed: int | None = 0
    structured_output: StructuredOutput = "json_schema"
    downgrade_on_rejection: bool = True
    send_images: bool = True
    max_image_bytes: int = 8_000_000
    max_response_bytes: int = 4_000_000
    extra_body: Mapping[str, Any] = field(default_factory=dict)
    prompt: PromptParams = field(default_factory=PromptParams)


class HttpStatusError(ReasonerError):
    """The endpoint answered with an HTTP error status.

    Attributes:
        status: the HTTP status code.
        body: the response body (text, possibly cut).
    """

    def __init__(self, message: str, status: int, body: str) -> None:
        super().__init__(message)
        self.status = status
        self.body = body


class DeadlineError(ReasonerError):
    """No (complete) answer came before the call's deadline."""


class ChatTransport(Protocol):
    """Sends one OpenAI chat-completions request body and returns the response object."""

    endpoint: str
    """Where requests go, for messages (``http://127.0.0.1:8000/v1``, ``llama.cpp in-process``)."""

    def complete(self, body: dict[str, Any], timeout_s: float) -> dict[str, Any]:
        """The chat-completion response for ``body`` within ``timeout_s`` seconds.

        Raises:
            DeadlineError: the deadline passed.
            ReasonerError: the request failed.
        """
        ...


class HttpChatTransport:
    """``POST {base_url}/chat/completions`` with the standard library and a whole-call deadline.

    Args:
        base_url: the OpenAI-style base URL, ``http(s)://host[:port][/path]``, usually ending in
            ``/v1``.
        api_key: sent as ``Authorization: Bearer``; None for local servers.
        max_response_bytes: a longer response is an error (bytes).

    Raises:
        ValueError: ``base_url`` is not an http(s) URL with a host.
    """

    def __init__(
        self, base_url: str, api_key: str | None = None, max_response_bytes: int = 4_000_000
    ) -> None:
        parsed = urllib.parse.urlsplit(base_url.strip())
        if parsed.scheme not in ("http", "https") or not parsed.hostname:
            raise ValueError(f"base_url must be an http(s) URL with a host, got {base_url!r}")
        self.endpoint = base_url.strip().rstrip("/")
        self._https = parsed.scheme == "https"
        self._host = parsed.hostname
        self._port = parsed.port
        self._path = parsed.path.rstrip("/") + "/chat/completions"
        self._api_key = api_key
        self._max_bytes = max_response_bytes

    def complete(self, body: dict[str, Any], timeout_s: float) -> dict[str, Any]:
        """POST ``body``; the response JSON.

        The deadline covers connecting, sending and reading the whole response, not just each
        socket operation: a server that trickles bytes is cut off too.

        Raises:
            HttpStatusError: a non-2xx status.
            ReasonerError: refused connection, deadline, network error, non-JSON body.
        """
        url = self.endpoint + "/chat/completions"
        deadline = time.monotonic() + timeout_s
        payload = json.dumps(body).encode("utf-8")
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if self._api_key:
            headers["Authorization"] = f"Bearer {self._api_key}"
        connection_type = http.client.HTTPSConnection if self._https else http.client.HTTPConnection
        connection = connection_type(self._host, self._port, timeout=timeout_s)
        try:
            connection.request("POST", self._path, body=payload, headers=headers)
            _set_timeout(connection, deadline)
            response = connection.getresponse()
            raw = self._read(response, connection, deadline, url)
            status = response.status
        except ConnectionRefusedError as error:
            raise ReasonerError(f"connection refused by {url}: is the model server running?") from error
        except TimeoutError as error:
            raise DeadlineError(f"no answer from {url} within {timeout_s:.2f} s") from error
        except (OSError, http.client.HTTPException) as error:
            raise ReasonerError(f"request to {url} failed: {type(error).__name__}: {error}") from error
        finally:
            connection.close()
        text = raw.decode("utf-8", errors="replace")
        if not 200 <= status < 300:
            hint = " (check the API key)" if status in (401, 403) else ""
            raise HttpStatusError(f"HTTP {status} from {url}{hint}: {_excerpt(text)}", status, text)
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise ReasonerError(f"{url} answered with a non-JSON body: {_excerpt(text)}") from error
        if not isinstance(data, dict):
            raise ReasonerError(f"{url} answered with JSON that is not an object: {_excerpt(text)}")
        return data

    def _read(
        self,
        response: http.client.HTTPResponse,
        connection: http.client.HTTPConnection,
        deadline: float,
        url: str,
    ) -> bytes:
        chunks: list[bytes] = []
        size = 0
        while True:
            _set_timeout(connection, deadline)
            chunk = response.read1(65536)
            if not chunk:
                return b"".join(chunks)
            size += len(chunk)
            if size > self._max_bytes:
                raise ReasonerError(f"response from {url} exceeds {self._max_bytes} bytes")
            chunks.append(chunk)


def _set_timeout(connection: http.client.HTTPConnection, deadline: float) -> None:
    remaining = deadline - time.monotonic()
    if remaining <= 0:
        raise TimeoutError("deadline passed")
    if connection.sock is not None:
        connection.sock.settimeout(remaining)


def _excerpt(text: str, limit: int = 300) -> str:
    flat = " ".join(text.split())
    return flat if len(flat) <= limit else flat[:limit] + "..."


class ChatReasoner:
    """A ``Reasoner`` over a chat model: prompts from ``prompts``, answers validated by the answer models.

    Args:
        transport: sends the chat request (HTTP, in-process llama.cpp, a test double).
        model: model name sent in each request (``"Qwen/Qwen3-VL-8B-Instruct"``, ``"qwen3-vl:8b"``).
        timeout_s: deadline of one call, request to parsed answer (seconds).
        params: generation, structured-output and prompt parameters.
    """

    def __init__(
        self, transport: ChatTransport, model: str, timeout_s: float = 60.0, params: ChatParams | None = None
    ) -> None:
        if timeout_s <= 0:
            raise ValueError(f"timeout_s must be > 0 seconds, got {timeout_s}")
        self.transport = transport
        self.model = model
        self.timeout_s = timeout_s
        self.params = params or ChatParams()
        self.structured_output: StructuredOutput = self.params.structured_output
        self._lock = threading.Lock()
        self._previous: dict[str, str] = {}

    # --- Reasoner protocol ---------------------------------------------------------------------

    def decompose(self, instruction: str, memory: MemorySummary, *, feedback: str | None = None) -> Plan:
        """A first plan for ``instruction`` from the model.

        Raises:
            ReasonerError: transport failure, deadline, or an answer that is not a valid ``Plan``.
        """
        prompt = prompts.decompose_prompt(
            instruction,
            memory,
            self._prompt_params(),
            feedback=feedback,
            previous_answer=self._echo("plan", feedback),
        )
        return self._ask(prompt, Plan)

    def replan(
        self,
        instruction: str,
        plan: Plan,
        memory: MemorySummary,
        event: SubtaskEvent,
        *,
        feedback: str | None = None,
    ) -> Plan:
        """The model's next plan after ``event``.

        Raises:
            ReasonerError: transport failure, deadline, or an answer that is not a valid ``Plan``.
        """
        prompt = prompts.replan_prompt(
            instruction,
            plan,
            memory,
            event,
            self._prompt_params(),
            feedback=feedback,
            previous_answer=self._echo("plan", feedback),
        )
        return self._ask(prompt, Plan)

    def verify(self, target: Target, candidates: list[Candidate]) -> Verification:
        """The model's choice among ``candidates``, with their best-view images when enabled.

        Raises:
            ReasonerError: transport failure, deadline, or an answer that is not a valid ``Verification``.
        """
        prompt = prompts.verify_prompt(
            target, candidates, self._prompt_params(), with_images=self.params.send_images
        )
        return self._ask(prompt, Verification)

    def label_room(self, object_labels: list[str]) -> str:
        """The model's room type for a room holding ``object_labels``.

        Raises:
            ReasonerError: transport failure, deadline, or an answer that is not a valid ``RoomLabel``.
        """
        prompt = prompts.label_room_prompt(object_labels, self._prompt_params())
        return self._ask(prompt, RoomLabel).label.strip()

    # --- one exchange --------------------------------------------------------------------------

    def _prompt_params(self) -> PromptParams:
        base = self.params.prompt
        if self.structured_output in ("json_object", "none") and not base.include_json_schema:
            # Nothing enforces the schema server-side, so the model must read it.
            return dataclasses.replace(base, include_json_schema=True)
        return base

    def _echo(self, schema_name: str, feedback: str | None) -> str | None:
        if feedback is None:
            return None
        with self._lock:
            return self._previous.get(schema_name)

    def _ask(self, prompt: ChatPrompt, model: type[prompts.AnswerT]) -> prompts.AnswerT:
        deadline = time.monotonic() + self.timeout_s
        image_urls = self._image_urls(prompt)
        try:
            response = self._send(prompt, image_urls, deadline)
        except HttpStatusError as error:
            if not self._should_downgrade(error):
                raise
            _LOG.warning(
                "%s rejected response_format (%s); asking without structured output from now on",
                self.transport.endpoint,
                error,
            )
            self.structured_output = "none"
            prompt = _with_schema_in_prompt(prompt)
            response = self._send(prompt, image_urls, deadline)
        text = self._content(response)
        with self._lock:
            self._previous[prompt.schema_name] = text
        try:
            return prompts.parse_answer(text, model)
        except AnswerParseError as error:
            if _finish_reason(response) == "length":
                raise AnswerParseError(
                    f"{error} (the answer was cut at max_tokens={self.params.max_tokens})", text
                ) from error
            raise

    def _send(self, prompt: ChatPrompt, image_urls: Mapping[str, str], deadline: float) -> dict[str, Any]:
        remaining = deadline - time.monotonic()
        late = f"no answer from {self.transport.endpoint} within the {self.timeout_s:g} s deadline"
        if remaining <= 0:
            raise DeadlineError(late)
        body = self.request_body(prompt, image_urls)
        start = time.monotonic()
        try:
            response = self.transport.complete(body, remaining)
        except DeadlineError as error:
            # The transport saw only what was left of the call's deadline; state the whole one.
            raise DeadlineError(late) from error
        _LOG.debug(
            "%s %s answered in %.2f s, usage %s",
            self.transport.endpoint,
            prompt.task,
            time.monotonic() - start,
            response.get("usage"),
        )
        return response

    def request_body(self, prompt: ChatPrompt, image_urls: Mapping[str, str]) -> dict[str, Any]:
        """The chat-completions request for ``prompt`` under the current structured-output mode."""
        body: dict[str, Any] = {
            "model": self.model,
            "messages": prompts.chat_messages(prompt, image_urls),
            "temperature": self.params.temperature,
            "max_tokens": self.params.max_tokens,
            "stream": False,
        }
        if self.params.seed is not None:
            body["seed"] = self.params.seed
        if self.structured_output == "json_schema":
            body["response_format"] = {
                "type": "json_schema",
                "json_schema": {"name": prompt.schema_name, "schema": prompt.schema, "strict": True},
            }
        elif self.structured_output == "llguidance":
            body["grammar"] = prompts.llguidance_grammar(prompt.schema)
        elif self.structured_output == "json_object":
            body["response_format"] = {"type": "json_object"}
        body.update(self.params.extra_body)
        return body

    def _image_urls(self, prompt: ChatPrompt) -> dict[str, str]:
        urls: dict[str, str] = {}
        for image in prompt.images:
            try:
                urls[image.node_id] = prompts.image_data_url(image.path, self.params.max_image_bytes)
            except ReasonerError as error:
                # A missing view degrades verification to text; it is not worth failing the call.
                _LOG.warning("verify: not sending the best view of %s: %s", image.node_id, error)
        return urls

    def _should_downgrade(self, error: HttpStatusError) -> bool:
        if not self.params.downgrade_on_rejection or self.structured_output == "none":
            return False
        body = error.body.lower()
        return error.status in (400, 415, 422, 500, 501) and any(
            word in body for word in _STRUCTURED_OUTPUT_WORDS
        )

    def _content(self, response: Mapping[str, Any]) -> str:
        """The answer text of a chat-completions response."""
        if "error" in response:
            raise ReasonerError(
                f"{self.transport.endpoint} reported an error: {_excerpt(json.dumps(response['error']))}"
            )
        try:
            message = response["choices"][0]["message"]
        except (KeyError, IndexError, TypeError) as error:
            shape = _excerpt(json.dumps(response, default=str))
            raise ReasonerError(
                f"{self.transport.endpoint}: no choices[0].message in the response: {shape}"
            ) from error
        content = message.get("content") if isinstance(message, Mapping) else None
        if isinstance(content, list):  # some servers return content parts
            content = "".join(part.get("text", "") for part in content if isinstance(part, Mapping))
        if not isinstance(content, str) or not content.strip():
            reason = _finish_reason(response)
            raise ReasonerError(
                f"{self.transport.endpoint} returned an empty answer (finish_reason {reason!r})"
            )
        return content


def _finish_reason(response: Mapping[str, Any]) -> Any:
    try:
        return response["choices"][0].get("finish_reason")
    except (KeyError, IndexError, TypeError, AttributeError):
        return None


def _with_schema_in_prompt(prompt: ChatPrompt) -> ChatPrompt:
    """``prompt`` with the answer schema pasted into its system message (no structured output)."""
    return dataclasses.replace(prompt, system=prompts.with_json_schema(prompt.system, prompt.schema))


class OpenAIReasoner(ChatReasoner):
    """The ``openai`` backend: a ``ChatReasoner`` over HTTP to an OpenAI-compatible endpoint.

    Args:
        base_url: the endpoint's base URL, e.g. ``http://gpu-box:8000/v1`` (vLLM),
            ``http://localhost:11434/v1`` (Ollama), ``http://127.0.0.1:8080/v1`` (llama.cpp).
        model: the served model name (``"Qwen/Qwen3-VL-8B-Instruct"``, ``"qwen3-vl:8b"``).
        api_key: bearer token, or None for servers without authentication.
        timeout_s: deadline of one call (seconds).
        params: generation, structured-output and prompt parameters.

    Raises:
        ValueError: ``base_url`` is not an http(s) URL, or ``timeout_s`` is not positive.
    """

    def __init__(
        self,
        base_url: str,
        model: str,
        api_key: str | None = None,
        timeout_s: float = 60.0,
        params: ChatParams | None = None,
    ) -> None:
        params = params or ChatParams()
        transport = HttpChatTransport(base_url, api_key, params.max_response_bytes)
        super().__init__(transport, model, timeout_s, params)
        self.base_url = transport.endpoint
