"""The exploration subtree end to end over fakes: a disk 'sensor' reveals a walled ground truth."""

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.occupancy import FREE, OCCUPIED, UNKNOWN, GridUpdate, OccupancyGrid
from memory.scene_graph import SceneGraph
from memory.types import Pose2D
from skills.following import FollowerParams
from skills.frontiers import FrontierTargets
from skills.instances import Detection as InstanceDetection
from skills.instances import InstancePool
from skills.scoring import VLScoreBook
from skills.selection import SelectionParams
from trees.actions.back_off_and_rotate import BackOffAndRotateParams
from trees.actions.follow_path import FollowPathParams
from trees.context import GoalSource
from trees.contract import check_blackboard_contract
from trees.policies import ClosestFrontierPolicy, NeSyPolicy
from trees.semantic import SemanticMemory
from trees.subtrees.exploration import build_exploration, build_search
from trees.subtrees.recovery import RecoveryParams


def _truth() -> np.ndarray:
    """60 x 80 cells (6 m x 8 m at 0.1 m): outer walls and an inner wall with a door."""
    truth = np.full((60, 80), FREE, dtype=np.int8)
    truth[0, :] = truth[-1, :] = OCCUPIED
    truth[:, 0] = truth[:, -1] = OCCUPIED
    truth[:, 40] = OCCUPIED
    truth[25:35, 40] = FREE  # a 1 m door
    return truth


def _reveal(grid: OccupancyGrid, truth: np.ndarray, pose: Pose2D, radius_m: float) -> GridUpdate:
    """Copy the ground truth inside a disk around the robot, stopping at walls by line of sight."""
    before = grid.state.copy()
    rc = grid.world_to_cell([pose.x, pose.y])
    r = int(radius_m / grid.resolution)
    for angle in np.linspace(-np.pi, np.pi, 360, endpoint=False):
        for step in range(r):
            row = int(rc[0] + step * np.sin(angle))
            col = int(rc[1] + step * np.cos(angle))
            if not (0 <= row < truth.shape[0] and 0 <= col < truth.shape[1]):
                break
            grid.state[row, col] = truth[row, col]
            if truth[row, col] == OCCUPIED:
                break
    changed = np.argwhere(before != grid.state).astype(np.int64)
    return GridUpdate(slice(0, truth.shape[0]), slice(0, truth.shape[1]), changed)


def test_explores_both_rooms_then_reports_done(make_ctx) -> None:
    truth = _truth()
    grid = OccupancyGrid(truth.shape, 0.1)
    ctx = make_ctx(grid=grid, pose=Pose2D(1.0, 1.0, 0.0), speed_mps=1.0)
    root = build_exploration(ctx, ClosestFrontierPolicy(delta_reached_m=0.5))
    check_blackboard_contract(root)
    tree = py_trees.trees.BehaviourTree(root)
    statuses = []
    for _ in range(3000):
        ctx.observation = ctx.robot.observe()
        ctx.map_updates.push(_reveal(grid, truth, ctx.pose, 2.5), ctx.pose)
        tree.tick()
        statuses.append(root.status)
        if root.status != Status.RUNNING:
            break
        ctx.clock.sleep(0.1)
    assert root.status == Status.SUCCESS
    assert Status.FAILURE not in statuses
    free_truth = truth == FREE
    assert (grid.state[free_truth] != UNKNOWN).mean() > 0.97
    assert ctx.robot.pose.x > 4.0 or len(ctx.robot.paths_sent) > 3  # it went through the door
    assert (grid.state[:, 41:] != UNKNOWN).any()
    assert ctx.robot.motions == []  # never stuck, so never a recovery


# ---------------------------------------------------------------------------- the stuck recovery

CODE = {Status.RUNNING: "R", Status.SUCCESS: "S", Status.FAILURE: "F", Status.INVALID: "-"}
QUICK_STUCK = FollowPathParams(follower=FollowerParams(stuck_window_s=2.0))
QUICK_RECOVERY = RecoveryParams(1, BackOffAndRotateParams(stall_window_s=1.0))


def _half_known(make_ctx, obstacle=None):
    """A 10 m x 10 m grid known free up to x = 5 m (frontier beyond), the robot at (1, 5)."""
    grid = OccupancyGrid((100, 100), 0.1)
    grid.state[:, :50] = FREE
    ctx = make_ctx(grid=grid, pose=Pose2D(1.0, 5.0, 0.0))
    ctx.robot.obstacle = obstacle
    events = []
    ctx.emit = lambda event, /, **data: events.append((event, data))
    root = build_exploration(
        ctx, ClosestFrontierPolicy(delta_reached_m=0.5), follow_params=QUICK_STUCK, recovery=QUICK_RECOVERY
    )
    changed = np.argwhere(grid.state == FREE).astype(np.int64)
    ctx.map_updates.push(GridUpdate(slice(0, 100), slice(0, 100), changed), ctx.pose)
    travel = next(node for node in root.iterate() if node.name == "Travel")
    return ctx, events, root, travel


def _travel_rows(ctx, root, travel, ticks, before_tick=None):
    """Per tick: Travel's children (Drive, BackOffAndRotate), Travel, and the number of paths sent."""
    rows = []
    for k in range(ticks):
        if before_tick is not None:
            before_tick(k, ctx)
        ctx.observation = ctx.robot.observe()
        root.tick_once()
        assert root.status == Status.RUNNING
        codes = "".join(CODE[c.status] for c in travel.children)
        rows.append(f"{codes} {CODE[travel.status]} {len(ctx.robot.paths_sent)}")
        ctx.clock.sleep(0.5)
    return rows


def test_a_stuck_robot_backs_off_and_turns_then_explores_on_from_there(make_ctx) -> None:
    # Glass at x = 3 m: the robot drives into it, the map never shows it.
    ctx, events, root, travel = _half_known(make_ctx, obstacle=lambda x, y: x > 3.0)
    rows = _travel_rows(ctx, root, travel, 15)
    # Against the glass from t = 2 s; stuck at t = 4 s (2 s window): recovery, 0.5 m back at 1 m/s,
    # then 90 degrees at 1 rad/s; Travel fails when it is done and the next step starts.
    assert rows == ["R- R 1"] * 8 + ["FR R 1"] * 5 + ["FS F 1", "R- R 2"]
    robot = ctx.robot
    assert robot.motions == [("back_off", 0.5), ("rotate", pytest.approx(np.pi / 2))]
    assert robot.paths_sent[0][0].tolist() == [1.0, 5.0]
    # The next path starts where the recovery left the robot: 0.5 m back from the glass.
    assert robot.paths_sent[1][0][0] == pytest.approx(3.0 - 0.5, abs=0.01)
    first_goal = tuple(robot.paths_sent[0][-1])
    assert ctx.blacklist.blocked([first_goal]).tolist() == [True]  # blacklisted as before
    names = [name for name, _ in events]
    assert names.count("stuck_recovery") == 1 and names.count("back_off_and_rotate") == 1
    assert names.index("follow_failed") < names.index("stuck_recovery") < names.index("back_off_and_rotate")


def test_a_path_blocked_on_the_map_is_not_a_stuck_robot(make_ctx) -> None:
    ctx, events, root, travel = _half_known(make_ctx)

    def drop_a_box(k, ctx):
        if k == 2:
            ctx.grid.state[48:51, 34:37] = OCCUPIED  # on the path, about 3.5 m along x

    rows = _travel_rows(ctx, root, travel, 12, before_tick=drop_a_box)
    # Blocked on tick 3; re-planned into the box once more (the fake planner ignores the map), which
    # blacklists the goal; the next goal is driven to. Never a recovery.
    assert rows == ["R- R 1"] * 2 + ["F- F 1"] * 2 + ["R- R 2"] * 7 + ["S- S 2"]
    assert ctx.robot.motions == [] and ctx.robot.stops == 1
    assert "stuck_recovery" not in [name for name, _ in events]


# ------------------------------------------------------------------- exhaustion and the policy


def _searching_with_one_instance_point(make_ctx, policy_for):
    """A fully known free map (no frontier left) and one active instance point 5 m away."""
    ctx = make_ctx()
    semantic = SemanticMemory(
        None,
        SceneGraph(),
        InstancePool(),
        VLScoreBook(ctx.grid.shape, ctx.grid.resolution, ctx.grid.origin),
        ImageMemory(None),
    )
    semantic.instances.add([InstanceDetection(6.0, 1.0, 0.6, "umbrella")], 0.0)
    ctx.semantic = semantic
    py_trees.blackboard.Blackboard.set(
        ctx.keys.frontier_targets,
        FrontierTargets(np.zeros((0, 2)), np.zeros(0, np.int64), np.zeros(0, np.int64)),
    )
    root = build_search(ctx, policy_for(ctx), [])
    root.tick_once()
    return root


def test_a_policy_that_never_selects_instance_points_is_exhausted_without_frontiers(make_ctx) -> None:
    # The frontier baseline ignores instance points: waiting on one would idle until the time limit.
    root = _searching_with_one_instance_point(make_ctx, lambda ctx: ClosestFrontierPolicy())
    assert root.status == Status.FAILURE
    exhausted = next(n for n in root.iterate() if n.name == "IsExplorationComplete")
    assert exhausted.feedback_message == "0 open targets"


def test_a_policy_that_selects_instance_points_explores_on_to_one(make_ctx) -> None:
    def nesy(ctx):
        return NeSyPolicy(ctx.grid, ctx.semantic, ctx.blacklist)

    root = _searching_with_one_instance_point(make_ctx, nesy)
    assert root.status == Status.RUNNING
    select = next(n for n in root.iterate() if n.name == "SelectFrontierGoal")
    goal = py_trees.blackboard.Blackboard.get(select.ctx.keys.goal)
    assert goal.kind == GoalSource.INSTANCE and goal.xy == (6.0, 1.0)


def test_the_no_ibtp_ablation_is_exhausted_like_the_baselines(make_ctx) -> None:
    def no_ibtp(ctx):
        return NeSyPolicy(
            ctx.grid, ctx.semantic, ctx.blacklist, selection=SelectionParams(use_instances=False)
        )

    root = _searching_with_one_instance_point(make_ctx, no_ibtp)
    assert root.status == Status.FAILURE
