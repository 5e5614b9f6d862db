"""HoldPosition: stand still for a while (let the cameras look around) — section 3.3's "hold"."""

from __future__ import annotations

from py_trees.common import Status

from trees.base import MissionBehaviour
from trees.context import MissionContext


class HoldPosition(MissionBehaviour):
    """Stop the robot and stay RUNNING for ``duration_s`` of mission time, then SUCCESS.

    Args:
        ctx: the mission context.
        duration_s: how long to hold, seconds (long enough for every camera to fire).
    """

    def __init__(self, ctx: MissionContext, duration_s: float = 3.0, name: str = "HoldPosition") -> None:
        super().__init__(name, ctx)
        self.duration_s = duration_s
        self._until = 0.0

    def initialise(self) -> None:
        """Stop and start the timer."""
        self.ctx.robot.stop()
        self._until = self.ctx.clock.now() + self.duration_s

    def update(self) -> Status:
        """RUNNING until the time is up."""
        left = self._until - self.ctx.clock.now()
        if left > 1e-9:
            self.feedback_message = f"holding {left:.1f} s"
            return Status.RUNNING
        self.feedback_message = "held"
        return Status.SUCCESS
