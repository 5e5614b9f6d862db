"""UpdateFrontiers: bring the frontier map up to date with every grid update, publish targets."""

from __future__ import annotations

from py_trees.common import Status

from skills.frontiers import FrontierMap, FrontierParams
from trees.base import MissionBehaviour
from trees.context import MissionContext

FRONTIER_CONSUMER = "frontiers"


class UpdateFrontiers(MissionBehaviour):
    """Feed each pending grid update (with the pose it was taken at) to the incremental frontier
    map — FoV wedge plus changed cells (``skills.frontiers``) — and write the clustered target
    points to ``frontier_targets``. Always SUCCESS.
    """

    def __init__(
        self, ctx: MissionContext, params: FrontierParams | None = None, name: str = "UpdateFrontiers"
    ) -> None:
        super().__init__(name, ctx, writes=(ctx.keys.frontier_targets,))
        self.frontier_map = FrontierMap(ctx.grid.shape, params)
        ctx.map_updates.subscribe(FRONTIER_CONSUMER)
        self._published_version = -1

    def update(self) -> Status:
        """Drain the backlog; re-cluster only when the frontier mask changed."""
        for grid_update, pose in self.ctx.map_updates.drain(FRONTIER_CONSUMER):
            self.frontier_map.update(self.ctx.grid, grid_update, pose)
        if self.frontier_map.version != self._published_version:
            targets = self.frontier_map.target_points(self.ctx.grid)
            self.write(self.ctx.keys.frontier_targets, targets)
            self._published_version = self.frontier_map.version
            self.feedback_message = f"{len(targets.points_xy)} targets, {self.frontier_map.count} cells"
        return Status.SUCCESS
