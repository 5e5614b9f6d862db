"""The rerun recording of a mission: map, robot, path, frontiers, camera and the tree, on the
``tick`` and ``sim_time`` timelines, saved headless to ``recording.rrd``.

Entity paths are fixed: ``world/map`` (the occupancy grid as an image, north up),
``world/robot``, ``world/path``, ``world/goal``, ``world/frontiers``, ``world/instances`` (instance
points with their confidence), ``world/scene_graph`` (nodes coloured by status, edges) — 2-D, in
map-image pixels so they overlay the map — ``camera/<name>/rgb``, ``tree/graph`` (nodes coloured by
status), ``tree/status`` (the tree as text), ``events`` and ``reasoner`` (plans and verifications
as text logs).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np
import numpy.typing as npt
import py_trees
import rerun as rr
from py_trees.common import Status

from memory.occupancy import OCCUPIED, UNKNOWN, OccupancyGrid
from trees.context import Goal, MissionContext
from trees.display import tree_layout, tree_text
from trees.keys import peek
from trees.semantic import SemanticMemory

STATUS_COLORS: dict[Status, tuple[int, int, int]] = {
    Status.SUCCESS: (40, 180, 70),
    Status.FAILURE: (220, 50, 50),
    Status.RUNNING: (240, 190, 30),
    Status.INVALID: (150, 150, 150),
}


def grid_image(grid: OccupancyGrid) -> npt.NDArray[np.uint8]:
    """The grid as an RGB image, north (+y) up: unknown grey, free white, occupied black."""
    img = np.full((*grid.shape, 3), 235, dtype=np.uint8)
    img[grid.state == UNKNOWN] = (128, 128, 128)
    img[grid.state == OCCUPIED] = (25, 25, 25)
    return np.ascontiguousarray(img[::-1])


def to_map_pixels(grid: OccupancyGrid, xy: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """Map-frame points ``(N, 2)`` metres -> pixel coordinates of :func:`grid_image`."""
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    u = (pts[:, 0] - grid.origin[0]) / grid.resolution
    v = grid.shape[0] - (pts[:, 1] - grid.origin[1]) / grid.resolution
    return np.stack([u, v], axis=1)


def save_map_png(
    grid: OccupancyGrid, trajectory: list[tuple[float, float]], path: Path, scale: int = 3
) -> None:
    """The final map with the robot's trajectory (blue) and start (green), as a PNG."""
    img = np.repeat(np.repeat(grid_image(grid), scale, axis=0), scale, axis=1)
    if trajectory:
        px = (to_map_pixels(grid, trajectory) * scale).astype(np.int32)
        cv2.polylines(img, [px.reshape(-1, 1, 2)], isClosed=False, color=(30, 90, 230), thickness=2)
        cv2.circle(img, (int(px[0, 0]), int(px[0, 1])), 3 * scale, (40, 180, 70), thickness=-1)
    cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))


class RerunRecorder:
    """A tick observer that writes the mission to an ``.rrd`` file.

    Args:
        path: the ``.rrd`` file to write.
        map_period_s: log the (large) map image at most this often, mission seconds.
    """

    def __init__(self, path: Path, map_period_s: float = 1.0) -> None:
        self.path = path
        self.map_period_s = map_period_s
        self.rec = rr.RecordingStream("vlnav")
        self.rec.save(str(path))
        self._last_map_t = -float("inf")
        self._trajectory: list[tuple[float, float]] = []
        self._tree_signature: tuple[str, ...] = ()
        self._camera_t: dict[str, float] = {}

    def on_tick(self, tick: int, ctx: MissionContext, root: py_trees.behaviour.Behaviour) -> None:
        """Log this tick's state."""
        rec = self.rec
        t = ctx.clock.now()
        rec.set_time("tick", sequence=tick)
        rec.set_time("sim_time", duration=t)
        grid = ctx.grid
        if t - self._last_map_t >= self.map_period_s:
            rec.log("world/map", rr.Image(grid_image(grid)))
            self._last_map_t = t
        pose = ctx.pose
        self._trajectory.append((pose.x, pose.y))
        robot_px = to_map_pixels(grid, [(pose.x, pose.y)])
        heading = np.array([[np.cos(pose.yaw), -np.sin(pose.yaw)]]) * (0.8 / grid.resolution)
        rec.log("world/robot", rr.Arrows2D(origins=robot_px, vectors=heading, colors=[(30, 90, 230)]))
        if tick % 10 == 1:
            rec.log(
                "world/trajectory",
                rr.LineStrips2D([to_map_pixels(grid, self._trajectory)], colors=[(30, 90, 230)]),
            )
        self._log_blackboard(ctx, grid)
        if ctx.semantic is not None and tick % 5 == 1:
            self._log_semantic(ctx.semantic, grid)
        self._log_cameras(ctx)
        self._log_tree(root)

    def note(self, t: float, event: str, /, **data: Any) -> None:
        """Log a mission event on ``events`` (plans and verifications also on ``reasoner``)."""
        self.rec.set_time("sim_time", duration=t)
        brief = ", ".join(f"{k}={v}" for k, v in data.items())
        self.rec.log("events", rr.TextLog(f"{event}: {brief}"[:2000]))
        if event in ("plan", "verified", "planner_failed", "planner_timeout"):
            self.rec.log("reasoner", rr.TextLog(f"{event}: {brief}"[:4000]))

    def _log_semantic(self, semantic: SemanticMemory, grid: OccupancyGrid) -> None:
        """Instance points with their confidence, and the scene graph coloured by status."""
        active = semantic.instances.active()
        if active:
            xy = [p.xy for p in active]
            labels = [f"{p.label} {p.confidence:.2f}" for p in active]
            self.rec.log(
                "world/instances",
                rr.Points2D(to_map_pixels(grid, xy), radii=3.0, colors=[(0, 180, 255)], labels=labels),
            )
        else:
            self.rec.log("world/instances", rr.Clear(recursive=False))
        drawing = semantic.graph.drawing()
        if len(drawing.node_ids):
            px = to_map_pixels(grid, drawing.positions[:, :2])
            self.rec.log(
                "world/scene_graph/nodes",
                rr.Points2D(px, radii=3.5, colors=drawing.colors, labels=list(drawing.labels)),
            )
            if len(drawing.edges):
                strips = [[px[a], px[b]] for a, b in drawing.edges]
                self.rec.log("world/scene_graph/edges", rr.LineStrips2D(strips, colors=[(120, 120, 120)]))

    def _log_blackboard(self, ctx: MissionContext, grid: OccupancyGrid) -> None:
        keys = ctx.keys
        path = peek(keys.path)
        if path is not None and len(path) >= 2:
            self.rec.log("world/path", rr.LineStrips2D([to_map_pixels(grid, path)], colors=[(20, 200, 90)]))
        else:
            self.rec.log("world/path", rr.Clear(recursive=False))
        goal: Goal | None = peek(keys.goal)
        if goal is not None:
            label = f"{goal.kind.value} {goal.score:.2f}"
            self.rec.log(
                "world/goal",
                rr.Points2D(
                    to_map_pixels(grid, [goal.xy]), radii=4.0, colors=[(230, 40, 200)], labels=[label]
                ),
            )
        targets = peek(keys.frontier_targets)
        points = getattr(targets, "points_xy", None)
        if points is not None:
            self.rec.log(
                "world/frontiers", rr.Points2D(to_map_pixels(grid, points), radii=2.0, colors=[(250, 140, 0)])
            )

    def _log_cameras(self, ctx: MissionContext) -> None:
        obs = ctx.observation
        if obs is None:
            return
        for frame in obs.cameras:
            if self._camera_t.get(frame.name) == frame.t:
                continue
            self._camera_t[frame.name] = frame.t
            self.rec.log(f"camera/{frame.name}/rgb", rr.Image(frame.rgb))

    def _log_tree(self, root: py_trees.behaviour.Behaviour) -> None:
        nodes = list(root.iterate())
        signature = tuple(str(n.id) for n in nodes)
        if signature != self._tree_signature:
            edges = [(str(n.id), str(c.id)) for n in nodes for c in n.children]
            self.rec.log("tree/graph", rr.GraphEdges(edges, graph_type="directed"))
            self._tree_signature = signature
            self._layout = tree_layout(root)
        self.rec.log(
            "tree/graph",
            rr.GraphNodes(
                [str(n.id) for n in nodes],
                labels=[n.name for n in nodes],
                colors=[STATUS_COLORS[n.status] for n in nodes],
                positions=[self._layout[str(n.id)] for n in nodes],
            ),
        )
        self.rec.log("tree/status", rr.TextDocument(tree_text(root)))

    def close(self) -> None:
        """Flush and close the recording."""
        self.rec.flush()
        self.rec.disconnect()
