"""The episode record: one structured record per mission, in the DESIGN.md schema."""

from __future__ import annotations

import enum
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any


class FailureCause(enum.Enum):
    """Why an episode failed (the fixed taxonomy of DESIGN.md); ``exception:<node path>`` is built."""

    TIMEOUT = "timeout"
    FALSE_REPORT = "false_report"
    NEVER_SAW_TARGET = "never_saw_target"
    SAW_BUT_NOT_REPORTED = "saw_but_not_reported"
    STUCK = "stuck"
    PLANNER_FAILURE = "planner_failure"
    REASONER_FAILURE = "reasoner_failure"
    CANCELLED = "cancelled"


def exception_cause(node_path: str) -> str:
    """The failure cause string for an exception raised in the node at ``node_path``."""
    return f"exception:{node_path}"


@dataclass
class EpisodeRecord:
    """One mission's outcome (DESIGN.md EPISODE), plus free-form ``extra`` measurements.

    Distances are metres, times simulated (or ROS) seconds; ``wall_s`` is wall-clock seconds.
    """

    suite: str
    episode: str
    scene: str
    method: str
    trial: int
    seed: int
    success: bool
    targets_total: int
    targets_found: int
    false_reports: int
    path_length_m: float
    shortest_path_m: float | None
    spl: float
    time_s: float
    time_limit_s: float
    mtur: float
    failure_cause: str | None
    reasoner_calls: int
    wall_s: float
    extra: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The record as a JSON-ready dict."""
        return asdict(self)

    def write(self, path: Path) -> None:
        """Write the record as pretty JSON to ``path``."""
        path.write_text(json.dumps(self.to_json(), indent=2, sort_keys=False) + "\n")


def max_time_usage_ratio(success: bool, time_s: float, time_limit_s: float) -> float:
    """MTUR: time used over the limit, 1.0 on failure (DESIGN.md)."""
    if not success or time_limit_s <= 0:
        return 1.0
    return min(1.0, time_s / time_limit_s)


def success_weighted_path_length(success: bool, shortest_m: float | None, taken_m: float) -> float:
    """SPL of one episode: S * l / max(l, p); 0 on failure or with no shortest path known."""
    if not success or shortest_m is None or shortest_m <= 0:
        return 0.0
    return shortest_m / max(shortest_m, taken_m)
