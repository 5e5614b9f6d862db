"""SelectApproachGoal: a free, clear-sighted standing spot near the verified object."""

import math

import py_trees
import pytest
from py_trees.common import Status

from memory.images import ImageMemory
from memory.occupancy import OCCUPIED, UNKNOWN
from memory.scene_graph import SceneGraph
from memory.types import Pose2D
from skills.approach import ApproachParams
from skills.instances import InstancePool
from skills.perception import Detection, DetectionRegion
from skills.scoring import VLScoreBook
from skills.verification import VerificationOutcome, VerificationResult
from trees.actions.select_approach_goal import SelectApproachGoal
from trees.context import GoalSource
from trees.semantic import SemanticMemory


def _setup(make_ctx, object_xy=(5.0, 5.0), pose=None):
    pose = pose or Pose2D(1.0, 1.0, 0.0)
    ctx = make_ctx(pose=pose)
    grid = ctx.grid
    graph = SceneGraph()
    det = Detection(
        "umbrella",
        0.8,
        (0, 0, 4, 4),
        16,
        (object_xy[0], object_xy[1], 0.5),
        2.0,
        DetectionRegion(0.0, 0.1, 0.8),
        "front",
        0.0,
    )
    graph.integrate([det], pose)
    ctx.semantic = SemanticMemory(
        None, graph, InstancePool(), VLScoreBook(grid.shape, grid.resolution, grid.origin), ImageMemory(None)
    )
    return ctx


def _verify(ctx, node_id="obj_1"):
    outcome = VerificationOutcome.VERIFIED if node_id else VerificationOutcome.NONE_MATCHED
    py_trees.blackboard.Blackboard.set(ctx.keys.verified, VerificationResult(outcome, node_id=node_id))


def _goal(ctx):
    return py_trees.blackboard.Blackboard.get(ctx.keys.goal)


def test_nothing_verified_fails(make_ctx) -> None:
    ctx = _setup(make_ctx)
    leaf = SelectApproachGoal(ctx)
    leaf.tick_once()
    assert leaf.status == Status.FAILURE and leaf.feedback_message == "nothing verified"
    _verify(ctx, None)  # a verdict without a node is nothing verified either
    leaf.tick_once()
    assert leaf.status == Status.FAILURE


def test_stands_on_the_free_spot_nearest_the_robot_within_reach(make_ctx) -> None:
    ctx = _setup(make_ctx)
    ctx.clock.sleep(2.5)
    _verify(ctx)
    leaf = SelectApproachGoal(ctx)
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    goal = _goal(ctx)
    # Robot at (1, 1), object at (5, 5): the disc of preferred_distance_m = 0.9 m around the
    # object is nearest the robot at the cell centre (4.45, 4.35) (0.85 m from the object; the
    # diagonal cell (4.35, 4.35) is 0.92 m away; ties go to the lower row).
    assert goal.xy == pytest.approx((4.45, 4.35))
    assert goal.kind == GoalSource.OBJECT
    assert goal.score == pytest.approx(0.8) and goal.selected_t == 2.5
    assert leaf.feedback_message.startswith(f"approach point ({goal.xy[0]:.1f}, {goal.xy[1]:.1f})")


def test_a_wall_between_robot_and_object_moves_the_spot_to_where_it_can_see(make_ctx) -> None:
    ctx = _setup(make_ctx, object_xy=(5.0, 1.0))
    ctx.grid.state[0:40, 45] = OCCUPIED  # a wall at x = 4.5 m between the robot (x = 1) and the object
    _verify(ctx)
    SelectApproachGoal(ctx).tick_once()
    x, y = _goal(ctx).xy
    assert 0.5 <= math.hypot(x - 5.0, y - 1.0) <= 1.1
    assert x > 4.5  # on the object's side of the wall
    # Without the robot's radius as clearance the cells hugging the wall would also qualify.
    assert x - 4.55 >= ctx.robot_radius_m


def test_an_unknown_neighbourhood_falls_back_to_the_object_position(make_ctx) -> None:
    ctx = _setup(make_ctx)
    ctx.grid.state[:] = UNKNOWN
    _verify(ctx)
    leaf = SelectApproachGoal(ctx, ApproachParams(clearance_m=0.2))
    leaf.tick_once()
    assert leaf.status == Status.SUCCESS
    assert _goal(ctx).xy == (5.0, 5.0)
    assert leaf.feedback_message.startswith("object position")


def test_an_object_above_the_cameras_is_not_approached_from_close_by(make_ctx) -> None:
    # The node's centre is 0.5 m up; with the cameras at 0.3 m (the mission's latest frame) it
    # stands above them, and the spot nearest where it was seen from wins over the nearer ring.
    ctx = _setup(make_ctx)
    ctx.eye_height_m = 0.3
    _verify(ctx)
    SelectApproachGoal(ctx).tick_once()
    assert _goal(ctx).xy == pytest.approx((4.25, 4.25))  # 1.06 m out, towards (1, 1)
    ctx.eye_height_m = 0.6  # cameras above it: the preferred 0.9 m ring first
    SelectApproachGoal(ctx).tick_once()
    assert _goal(ctx).xy == pytest.approx((4.45, 4.35))
