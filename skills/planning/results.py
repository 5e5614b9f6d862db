"""Typed planning results: a path in the map frame, or an error code with a message (never None)."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np
import numpy.typing as npt


class PlanErrorCode(Enum):
    """Why no path was returned."""

    START_OCCUPIED = "start_occupied"
    """The start is outside the map, or blocked with no traversable cell within the snap radius."""
    GOAL_OCCUPIED = "goal_occupied"
    """The goal cell is blocked (inside an obstacle or its inflation margin)."""
    GOAL_OUTSIDE_MAP = "goal_outside_map"
    """The goal lies outside the grid."""
    NO_PATH = "no_path"
    """Start and goal are valid but not connected (or the goal is UNKNOWN and unknown is not attempted)."""


class PlannerNotReadyError(RuntimeError):
    """``plan()`` was called before any ``update()`` gave the planner a grid (a programming error)."""


def _empty_path() -> npt.NDArray[np.float64]:
    return np.zeros((0, 2), dtype=np.float64)


@dataclass(frozen=True)
class PlanResult:
    """The outcome of one planning query.

    Attributes:
        ok: True when ``path`` is a valid path.
        path: ``(N, 2)`` float64 ``(x, y)`` waypoints, metres, map frame, from the start to the goal;
            ``(0, 2)`` on failure.
        length_m: Euclidean length of ``path``, metres (0 on failure).
        error: the error code on failure, None on success.
        message: human-readable detail (what failed, or notes such as a snapped start).
    """

    ok: bool
    path: npt.NDArray[np.float64]
    length_m: float
    error: PlanErrorCode | None
    message: str

    @classmethod
    def success(cls, path: npt.NDArray[np.float64], message: str = "") -> PlanResult:
        """A successful result for the ``(N, 2)`` map-frame ``path`` (metres); the length is computed."""
        pts = np.asarray(path, dtype=np.float64).reshape(-1, 2)
        length = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) if len(pts) > 1 else 0.0
        return cls(ok=True, path=pts, length_m=length, error=None, message=message)

    @classmethod
    def failure(cls, error: PlanErrorCode, message: str) -> PlanResult:
        """A failed result with an empty ``(0, 2)`` path."""
        return cls(ok=False, path=_empty_path(), length_m=0.0, error=error, message=message)
