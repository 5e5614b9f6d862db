"""The run folder every run writes (DESIGN.md): episode.json, events.jsonl, reasoner_calls.jsonl,
recording.rrd and best-view images."""

from __future__ import annotations

import datetime as dt
import json
import math
from pathlib import Path
from typing import Any, TextIO

import numpy as np


def default_run_dir(root: Path = Path("runs")) -> Path:
    """``runs/<UTC timestamp>/``, made unique with a suffix if it exists already."""
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%d-%H%M%S")
    candidate = root / stamp
    n = 1
    while candidate.exists():
        candidate = root / f"{stamp}-{n}"
        n += 1
    return candidate


def _jsonable(value: Any) -> Any:
    """Convert numpy scalars/arrays and non-finite floats into plain JSON values."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, str | int | float | bool) or value is None:
        return value
    return str(value)


class RunFolder:
    """Owns one run's output folder; every line is flushed at once so nothing recorded is lost.

    Args:
        path: the folder; created with ``images/`` inside.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        self.images = path / "images"
        self.images.mkdir(parents=True, exist_ok=True)
        self._events: TextIO = (path / "events.jsonl").open("a", encoding="utf-8")
        self._calls: TextIO = (path / "reasoner_calls.jsonl").open("a", encoding="utf-8")

    @property
    def episode_path(self) -> Path:
        """``episode.json``."""
        return self.path / "episode.json"

    @property
    def recording_path(self) -> Path:
        """``recording.rrd``."""
        return self.path / "recording.rrd"

    def event(self, t: float, event: str, /, **data: Any) -> None:
        """Append one event line ``{"t", "event", ...data}`` to ``events.jsonl``."""
        record = {"t": round(float(t), 3), "event": event, **_jsonable(data)}
        self._events.write(json.dumps(record) + "\n")
        self._events.flush()

    def reasoner_call(self, record: dict[str, Any]) -> None:
        """Append one reasoner call record to ``reasoner_calls.jsonl``."""
        self._calls.write(json.dumps(_jsonable(record)) + "\n")
        self._calls.flush()

    def close(self) -> None:
        """Close the log files (idempotent)."""
        for handle in (self._events, self._calls):
            if not handle.closed:
                handle.close()

    def __enter__(self) -> RunFolder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
