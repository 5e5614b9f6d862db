"""UpdateFrontiers: bring the frontier map up to date with every grid update, publish targets."""

from __future__ import annotations

from py_trees.common import Status

from skills.frontiers import FrontierMap, FrontierParams
from skills.view_coverage import ViewCoverage, with_view_targets
from trees.base import MissionBehaviour
from trees.context import MissionContext

FRONTIER_CONSUMER = "frontiers"


class UpdateFrontiers(MissionBehaviour):
    """Feed each pending grid update (with the pose it was taken at) to the incremental frontier
    map — FoV wedge plus changed cells (``skills.frontiers``) — and write the clustered target
    points to ``frontier_targets``. Always SUCCESS.

    With ``views`` (the vlnav methods), the latest observation's camera frames also mark the
    cells they viewed, and the view target points of the closed rooms no camera has seen up close
    (``skills.view_coverage``) are published after the frontier points.
    """

    def __init__(
        self,
        ctx: MissionContext,
        params: FrontierParams | None = None,
        views: ViewCoverage | None = None,
        name: str = "UpdateFrontiers",
    ) -> None:
        super().__init__(name, ctx, writes=(ctx.keys.frontier_targets,))
        self.frontier_map = FrontierMap(ctx.grid.shape, params)
        self.views = views
        ctx.map_updates.subscribe(FRONTIER_CONSUMER)
        self._published: tuple[int, int] = (-1, -1)

    def update(self) -> Status:
        """Drain the backlog; re-cluster only when the frontier mask changed."""
        for grid_update, pose in self.ctx.map_updates.drain(FRONTIER_CONSUMER):
            self.frontier_map.update(self.ctx.grid, grid_update, pose)
        views = self.views
        if views is not None:
            if self.ctx.observation is not None:
                views.observe(self.ctx.observation)
            views.update(self.ctx.grid, self.frontier_map.mask, self.ctx.clock.now())
        version = (self.frontier_map.version, views.version if views is not None else 0)
        if version != self._published:
            targets = self.frontier_map.target_points(self.ctx.grid)
            frontier_count = len(targets.points_xy)
            if views is not None:
                targets = with_view_targets(targets, views.targets)
            self.write(self.ctx.keys.frontier_targets, targets)
            self._published = version
            self.feedback_message = (
                f"{frontier_count} targets, {self.frontier_map.count} cells"
                f", {len(targets.points_xy) - frontier_count} view targets"
            )
        return Status.SUCCESS
