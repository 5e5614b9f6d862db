"""What every behaviour of a mission shares: the services it calls and the map updates it consumes.

Behaviours receive a :class:`MissionContext` at construction (configuration, no middleware);
data that flows from leaf to leaf goes through the blackboard (see ``trees.keys``).
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt

from memory.occupancy import GridUpdate, OccupancyGrid
from memory.types import Observation, Pose2D
from skills.selection import Blacklist
from trees.keys import BlackboardKeys
from trees.protocols import Clock, Robot
from trees.semantic import SemanticMemory


class PathPlanner(Protocol):
    """A planner over the occupancy grid (``skills.planning`` implements it)."""

    def update(self, grid: OccupancyGrid, update: GridUpdate | None) -> None:
        """Bring the planner's model up to date with ``grid`` (``None``: rebuild from scratch)."""
        ...

    def plan(self, start_xy: Any, goal_xy: Any, attempt_unknown: bool | None = None) -> Any:
        """A ``skills.planning.PlanResult`` from ``start_xy`` to ``goal_xy`` (metres, map frame)."""
        ...


class GoalSource(enum.Enum):
    """Where a goal came from (section 3.3 of the paper)."""

    FRONTIER = "frontier"
    INSTANCE = "instance"
    OBJECT = "object"


@dataclass(frozen=True)
class Goal:
    """A navigation goal in the map frame.

    Attributes:
        xy: goal position, metres.
        kind: frontier point, instance point, or a verified object's view pose.
        score: the score that selected it (method-dependent; 0 when unscored).
        terms: the score's components by name, for the live view and the record.
        selected_t: mission time of the selection, seconds.
    """

    xy: tuple[float, float]
    kind: GoalSource
    score: float = 0.0
    terms: dict[str, float] = field(default_factory=dict)
    selected_t: float = 0.0


@dataclass(frozen=True)
class FollowStatus:
    """Progress along the current path: fraction done (0..1) and metres left."""

    progress: float
    remaining_m: float


class MapUpdateQueue:
    """Fans every grid update out to named consumers, each draining its own backlog.

    A consumer that is not ticked for a while (a subtree not running) catches up on its next
    tick with every update it missed, so incremental structures never drift from the grid.
    """

    def __init__(self) -> None:
        self._backlogs: dict[str, list[tuple[GridUpdate, Pose2D]]] = {}

    def subscribe(self, consumer: str) -> None:
        """Start collecting updates for ``consumer`` (idempotent)."""
        self._backlogs.setdefault(consumer, [])

    def push(self, update: GridUpdate, pose: Pose2D) -> None:
        """Record an update (taken at ``pose``) for every subscribed consumer."""
        for backlog in self._backlogs.values():
            backlog.append((update, pose))

    def drain(self, consumer: str) -> list[tuple[GridUpdate, Pose2D]]:
        """Every update ``consumer`` has not seen yet, oldest first; empties its backlog."""
        backlog = self._backlogs.get(consumer)
        if backlog is None:
            raise KeyError(f"map-update consumer {consumer!r} never subscribed")
        out = list(backlog)
        backlog.clear()
        return out


def merge_updates(updates: list[GridUpdate]) -> GridUpdate | None:
    """One update covering several: the union box and every changed cell once; ``None`` if empty."""
    if not updates:
        return None
    if len(updates) == 1:
        return updates[0]
    r0 = min(u.rows.start for u in updates)
    r1 = max(u.rows.stop for u in updates)
    c0 = min(u.cols.start for u in updates)
    c1 = max(u.cols.stop for u in updates)
    changed = np.concatenate([u.changed for u in updates], axis=0)
    if len(changed):
        changed = np.unique(changed, axis=0)
    return GridUpdate(rows=slice(r0, r1), cols=slice(c0, c1), changed=changed.astype(np.int64))


EventSink = Callable[..., None]


def _discard_event(event: str, /, **data: Any) -> None:
    """The default event sink: drop everything."""


@dataclass
class MissionContext:
    """Services and shared state of one mission.

    Attributes:
        robot: the robot the leaves drive.
        clock: mission time.
        grid: the occupancy grid the executive integrates every observation into.
        planner: the path planner over ``grid``.
        keys: this mission's blackboard keys.
        map_updates: grid updates for incremental consumers (frontiers, planner).
        observation: the latest observation (set by the executive before each tick).
        emit: ``emit(event, **data)`` records an event in the mission log.
        robot_radius_m: the robot's footprint radius, metres.
        blacklist: goals that failed this mission.
        max_goal_failures: a goal that fails this many times (a blocked path, re-planned into the
            same block) is blacklisted.
        semantic: detector, scene graph, instance points, VL scores (missions with targets).
        worker: runs slow calls (reasoner verification) off the tick; ``None`` runs them inline.
        eye_height_m: height of the lowest camera's optical centre above the floor, metres, from
            the latest observation with a frame (None before any).
    """

    robot: Robot
    clock: Clock
    grid: OccupancyGrid
    planner: PathPlanner
    keys: BlackboardKeys
    map_updates: MapUpdateQueue = field(default_factory=MapUpdateQueue)
    observation: Observation | None = None
    emit: EventSink = _discard_event
    robot_radius_m: float = 0.3
    blacklist: Blacklist = field(default_factory=lambda: Blacklist(radius_m=0.75))
    max_goal_failures: int = 2
    semantic: SemanticMemory | None = None
    worker: Executor | None = None
    eye_height_m: float | None = None
    _goal_failures: dict[tuple[float, float], int] = field(default_factory=dict, repr=False)

    def report_goal_failure(self, goal_xy: tuple[float, float], reason: str, immediate: bool = False) -> bool:
        """Count a failure of the goal at ``goal_xy``; blacklist it at the limit (or at once).

        Returns:
            True when the goal is now blacklisted.
        """
        key = (round(goal_xy[0], 1), round(goal_xy[1], 1))
        count = self._goal_failures.get(key, 0) + 1
        self._goal_failures[key] = count
        if immediate or count >= self.max_goal_failures:
            self.blacklist.add(goal_xy, self.clock.now(), reason)
            self.emit("goal_blacklisted", xy=list(goal_xy), reason=reason, failures=count)
            return True
        return False

    def need_semantic(self) -> SemanticMemory:
        """The semantic memory; a leaf that needs it fails loudly when the mission has none."""
        if self.semantic is None:
            raise RuntimeError("this leaf needs the semantic memory, and the mission was built without one")
        return self.semantic

    @property
    def pose(self) -> Pose2D:
        """The robot pose of the latest observation (raises before the first one)."""
        if self.observation is None:
            raise RuntimeError("no observation yet: the executive must observe before ticking")
        return self.observation.pose


def path_length(path: npt.NDArray[np.float64]) -> float:
    """Length of a polyline ``(N, 2)``, metres."""
    if len(path) < 2:
        return 0.0
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
