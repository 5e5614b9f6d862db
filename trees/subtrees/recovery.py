"""The stuck recovery: when driving fails because the robot is stuck, free it, a bounded number
of times per goal, before the failure takes its usual course.

::

    [?] RecoverWhenStuck         (a selector with memory, see below)
        <body>                    drives: its FollowPath fails with the ``stuck`` error code
        <recovery>                BackOffAndRotate (then, for a retry, a re-plan from where it stands)

"Stuck" is FollowPath's error code for a robot that stopped making progress: it records it as
the reason of the goal's blacklist entry (and in its ``follow_failed`` event). Every other failure
(a blocked path, an invalid goal, a planning error, a watchdog) passes straight through.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import py_trees
from py_trees.common import Access, Status

from trees.actions.back_off_and_rotate import BackOffAndRotateParams
from trees.context import MissionContext

STUCK = "stuck"
"""FollowPath's error code (blacklist reason) for a robot that made no progress for its window."""


@dataclass(frozen=True)
class RecoveryParams:
    """How the subtrees recover from a stuck robot.

    Attributes:
        max_recoveries_per_goal: recoveries allowed per goal in one mission (count, >= 0; 0
            turns the recovery off). Goals within 0.1 m of each other count as one.
        back_off: the BackOffAndRotate leaf's parameters.
    """

    max_recoveries_per_goal: int = 1
    back_off: BackOffAndRotateParams = field(default_factory=BackOffAndRotateParams)

    def __post_init__(self) -> None:
        if self.max_recoveries_per_goal < 0:
            raise ValueError(
                f"RecoveryParams.max_recoveries_per_goal must be >= 0, got {self.max_recoveries_per_goal}"
            )


def goal_key(xy: tuple[float, float]) -> tuple[float, float]:
    """The per-goal counting key of a map-frame position (metres rounded to 0.1 m)."""
    return (round(xy[0], 1), round(xy[1], 1))


class RecoverWhenStuck(py_trees.composites.Selector):
    """Tick ``body``; when it fails *stuck* and its goal has recoveries left, tick ``recovery``.

    Like a selector with memory: RUNNING and SUCCESS of the body pass through; a body failure
    that is not "stuck" (no ``stuck`` blacklist entry added since the body started), or whose goal
    has used its ``max_recoveries_per_goal``, is this node's FAILURE at once, exactly as without
    the recovery. Otherwise the recovery runs to its end (RUNNING meanwhile); then

    - with ``retry`` and a successful recovery, the body starts over (the recovery is reset, so
      the tree shows the body's fresh run and a later failure reports the body's cause);
    - otherwise this node FAILS, and the caller's usual failure handling goes on from the pose
      the recovery reached.

    The count per goal lives on the blackboard (``keys.recoveries``), so it holds across subtree
    swaps within the mission. Each recovery started emits a ``stuck_recovery`` event.

    Args:
        name: node name.
        ctx: the mission context (blacklist, clock, keys, events).
        body: the driving subtree.
        recovery: what frees the robot (SUCCESS when it moved).
        max_recoveries_per_goal: see :class:`RecoveryParams`.
        retry: start the body again after a successful recovery.
    """

    def __init__(
        self,
        name: str,
        ctx: MissionContext,
        body: py_trees.behaviour.Behaviour,
        recovery: py_trees.behaviour.Behaviour,
        max_recoveries_per_goal: int = 1,
        retry: bool = False,
    ) -> None:
        super().__init__(name, memory=True, children=[body, recovery])
        if max_recoveries_per_goal < 0:
            raise ValueError(f"max_recoveries_per_goal must be >= 0, got {max_recoveries_per_goal}")
        self.ctx = ctx
        self.max_recoveries_per_goal = max_recoveries_per_goal
        self.retry = retry
        self._bb = self.attach_blackboard_client(name=name)
        self._bb.register_key(key=ctx.keys.recoveries, access=Access.WRITE)
        self._recovering = False
        self._body_started_t = 0.0

    @property
    def body(self) -> py_trees.behaviour.Behaviour:
        """The driving subtree."""
        return self.children[0]

    @property
    def recovery(self) -> py_trees.behaviour.Behaviour:
        """The recovery subtree."""
        return self.children[1]

    def recoveries(self, xy: tuple[float, float]) -> int:
        """Recoveries run so far this mission for the goal at ``xy`` (map frame, metres)."""
        return self._counts().get(goal_key(xy), 0)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """Body, or recovery after a stuck failure (see the class docstring)."""
        if self.status != Status.RUNNING:
            if self.recovery.status != Status.INVALID:
                self.recovery.stop(Status.INVALID)  # a previous run's recovery is history
            self._start_body()
            self.initialise()
        while True:
            active = self.recovery if self._recovering else self.body
            yield from active.tick()
            self.current_child = active
            if active.status == Status.RUNNING:
                self.status = Status.RUNNING
                yield self
                return
            if active is self.body:
                if active.status == Status.SUCCESS or not self._claim_recovery():
                    self.stop(active.status)
                    yield self
                    return
                self._recovering = True
                continue
            if active.status == Status.SUCCESS and self.retry:
                self.recovery.stop(Status.INVALID)
                self._start_body()
                continue
            self.stop(Status.FAILURE)
            yield self
            return

    def _start_body(self) -> None:
        self._recovering = False
        self._body_started_t = self.ctx.clock.now()
        self.current_child = self.body

    def _claim_recovery(self) -> bool:
        """Whether the body's failure was "stuck" with recoveries left for its goal (counted)."""
        stuck = [e for e in self.ctx.blacklist.entries if e.reason == STUCK and e.t >= self._body_started_t]
        if not stuck:
            return False
        xy = stuck[-1].xy
        counts = self._counts()
        used = counts.get(goal_key(xy), 0)
        if used >= self.max_recoveries_per_goal:
            self.feedback_message = f"stuck again: {used} recoveries used for this goal"
            return False
        counts[goal_key(xy)] = used + 1
        self._bb.set(self.ctx.keys.recoveries, counts, overwrite=True)
        self.feedback_message = f"stuck: recovery {used + 1} of {self.max_recoveries_per_goal}"
        self.ctx.emit(
            "stuck_recovery",
            goal=[round(xy[0], 2), round(xy[1], 2)],
            attempt=used + 1,
            limit=self.max_recoveries_per_goal,
            retry=self.retry,
        )
        return True

    def _counts(self) -> dict[tuple[float, float], int]:
        key = self.ctx.keys.recoveries
        return dict(self._bb.get(key)) if self._bb.exists(key) else {}
