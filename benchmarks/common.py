"""Shared pieces of the benchmarks: the record format of DESIGN.md and a median timer.

Every benchmark compares our implementation against a peer run in the same process on the same
inputs; ``ratio = peer_ms / ours_ms`` (> 1 means we are faster).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any


@dataclass
class BenchRecord:
    """One benchmark result in the DESIGN.md record format."""

    name: str
    workload: str
    ours_ms: float
    peer: str
    peer_ms: float
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def ratio(self) -> float:
        """Peer time over our time; > 1 means we are faster."""
        return self.peer_ms / self.ours_ms if self.ours_ms > 0 else float("inf")

    def to_json(self) -> dict[str, Any]:
        """The record as a JSON-ready dict, ratio included."""
        data = asdict(self)
        data["ratio"] = self.ratio
        return data


def median_ms(fn: Callable[[], object], repeats: int, warmup: int = 1) -> tuple[float, list[float]]:
    """Run ``fn`` ``warmup + repeats`` times; return the median and all timed samples, milliseconds."""
    for _ in range(warmup):
        fn()
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        samples.append((time.perf_counter() - t0) * 1000.0)
    return statistics.median(samples), samples


def percentile(samples: list[float], q: float) -> float:
    """The ``q``-th percentile (0..100) of ``samples`` by linear interpolation."""
    ordered = sorted(samples)
    if not ordered:
        return float("nan")
    pos = (len(ordered) - 1) * q / 100.0
    lo = int(pos)
    hi = min(lo + 1, len(ordered) - 1)
    return ordered[lo] + (ordered[hi] - ordered[lo]) * (pos - lo)
