"""Frontier policies: closest frontier, NeSy (instances, ablations, blacklist), value map."""

import numpy as np
import pytest

from memory.images import ImageMemory
from memory.occupancy import FREE, OccupancyGrid
from memory.scene_graph import SceneGraph
from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from skills.instances import Detection as InstanceDetection
from skills.instances import InstancePool
from skills.scoring import ScoringParams, VLScoreBook, world_to_cells
from skills.selection import Blacklist, SelectionParams
from skills.value_map import ValueMap
from trees.context import GoalSource
from trees.policies import ClosestFrontierPolicy, NeSyPolicy, ValueMapPolicy
from trees.semantic import SemanticMemory


def test_closest_frontier_policy_returns_the_nearest_beyond_delta_or_none() -> None:
    targets = FrontierTargets(
        np.array([[3.0, 0.0], [1.5, 0.0], [0.5, 0.0]]), np.zeros(3, np.int64), np.ones(3, np.int64)
    )
    policy = ClosestFrontierPolicy(delta_reached_m=1.0)
    goal = policy(Pose2D(0, 0, 0), targets, Blacklist(radius_m=0.5), 0.0)
    assert goal is not None and goal.xy == (1.5, 0.0) and goal.kind == GoalSource.FRONTIER
    assert goal.terms == {"distance_m": 1.5}
    far = ClosestFrontierPolicy(delta_reached_m=5.0)
    assert far(Pose2D(0, 0, 0), targets, Blacklist(radius_m=0.5), 0.0) is None


# --- NeSyPolicy and ValueMapPolicy ------------------------------------------------------------

ROBOT = Pose2D(1.0, 1.0, 0.0)
NEAR, FAR = (3.05, 1.05), (8.05, 1.05)  # 2.0 m and 7.0 m from the robot (cell centres)


def _frontiers(points):
    n = len(points)
    return FrontierTargets(np.array(points, dtype=np.float64), np.zeros(n, np.int64), np.ones(n, np.int64))


def _semantic(value_map=False):
    grid = OccupancyGrid((100, 100), 0.1)
    grid.state[:] = FREE  # no unknown cell anywhere: S_unknown = 0 for every frontier point
    semantic = SemanticMemory(
        None,
        SceneGraph(),
        InstancePool(),
        VLScoreBook(grid.shape, grid.resolution, grid.origin),
        ImageMemory(None),
        value_map=ValueMap(grid.shape, grid.resolution, grid.origin) if value_map else None,
    )
    return grid, semantic


def _set_vl(semantic, xy, s_vl):
    row, col = world_to_cells([xy], semantic.vl_book.resolution, semantic.vl_book.origin)[0]
    semantic.vl_book.scores[row, col] = s_vl


def _nesy(scoring=None, selection=None, blacklist=None):
    grid, semantic = _semantic()
    _set_vl(semantic, NEAR, 0.1)
    _set_vl(semantic, FAR, 0.9)
    blacklist = blacklist if blacklist is not None else Blacklist(radius_m=0.5)
    return NeSyPolicy(grid, semantic, blacklist, scoring, selection), semantic, blacklist


def test_nesy_instance_points_beat_frontiers() -> None:
    policy, semantic, blacklist = _nesy()
    semantic.instances.add([InstanceDetection(5.0, 5.0, 0.6, "umbrella")], 0.0)
    goal = policy(ROBOT, _frontiers([NEAR, FAR]), blacklist, 1.0)
    assert goal is not None and goal.kind == GoalSource.INSTANCE
    assert goal.xy == (5.0, 5.0) and goal.score == pytest.approx(0.6) and goal.selected_t == 1.0


def test_nesy_default_ranks_by_distance_when_nothing_is_unknown() -> None:
    policy, _, blacklist = _nesy()
    goal = policy(ROBOT, _frontiers([FAR, NEAR]), blacklist, 0.0)
    # S_NeSy = 0.5 / (1 + d) + S_VL * S_unknown, and S_unknown = 0 on a fully known map.
    assert goal is not None and goal.kind == GoalSource.FRONTIER and goal.xy == NEAR
    d = np.hypot(NEAR[0] - 1.0, NEAR[1] - 1.0)
    assert goal.score == pytest.approx(0.5 / (1.0 + d))
    assert goal.terms["s_vl"] == pytest.approx(0.1) and goal.terms["s_unknown"] == 0.0


def test_nesy_without_ibtp_ignores_instance_points() -> None:
    policy, semantic, blacklist = _nesy(selection=SelectionParams(use_instances=False))
    semantic.instances.add([InstanceDetection(5.0, 5.0, 0.95, "umbrella")], 0.0)
    goal = policy(ROBOT, _frontiers([NEAR, FAR]), blacklist, 0.0)
    assert goal is not None and goal.kind == GoalSource.FRONTIER and goal.xy == NEAR


def test_nesy_without_curiosity_ranks_by_s_vl_only() -> None:
    policy, _, blacklist = _nesy(scoring=ScoringParams(use_distance=False, use_unknown=False))
    goal = policy(ROBOT, _frontiers([NEAR, FAR]), blacklist, 0.0)
    assert goal is not None and goal.xy == FAR
    assert goal.score == pytest.approx(0.9)  # S_NeSy = w_VL S_VL, nothing else


def test_nesy_respects_the_mission_blacklist() -> None:
    policy, semantic, blacklist = _nesy(scoring=ScoringParams(use_distance=False, use_unknown=False))
    semantic.instances.add([InstanceDetection(5.0, 5.0, 0.6, "umbrella")], 0.0)
    blacklist.add((5.0, 5.0), 0.0, "no path")  # added after construction: the policy shares it
    blacklist.add(FAR, 0.0, "stuck")
    goal = policy(ROBOT, _frontiers([NEAR, FAR]), blacklist, 0.0)
    assert goal is not None and goal.kind == GoalSource.FRONTIER and goal.xy == NEAR
    blacklist.add(NEAR, 0.0, "stuck")
    assert policy(ROBOT, _frontiers([NEAR, FAR]), blacklist, 0.0) is None


def test_nesy_with_no_frontier_and_no_instance_holds() -> None:
    policy, _, blacklist = _nesy()
    assert policy(ROBOT, _frontiers([]), blacklist, 0.0) is None


def _value_policy(values, delta_reached_m=1.0):
    grid, semantic = _semantic(value_map=True)
    for xy, value in values.items():
        row, col = world_to_cells([xy], grid.resolution, grid.origin)[0]
        semantic.value_map.values[row, col] = value
    return ValueMapPolicy(semantic, delta_reached_m)


def test_value_map_policy_needs_a_value_map() -> None:
    _, semantic = _semantic(value_map=False)
    with pytest.raises(ValueError, match="value map"):
        ValueMapPolicy(semantic)


def test_value_map_ranks_by_value_then_distance() -> None:
    mid = (5.05, 1.05)
    policy = _value_policy({FAR: 0.8, mid: 0.8, NEAR: 0.3})
    goal = policy(ROBOT, _frontiers([NEAR, FAR, mid]), Blacklist(radius_m=0.5), 2.0)
    # FAR and mid tie on value: the nearer one (mid, 4 m) wins.
    assert goal is not None and goal.xy == mid and goal.kind == GoalSource.FRONTIER
    assert goal.score == pytest.approx(0.8) and goal.selected_t == 2.0
    assert goal.terms == {"value": pytest.approx(0.8), "distance_m": pytest.approx(np.hypot(4.05, 0.05))}
    # Nothing seen yet: every value is 0 and the nearest point wins.
    unseen = _value_policy({})
    goal = unseen(ROBOT, _frontiers([FAR, mid, NEAR]), Blacklist(radius_m=0.5), 0.0)
    assert goal is not None and goal.xy == NEAR


def test_value_map_skips_reached_and_blacklisted_points() -> None:
    policy = _value_policy({(1.55, 1.05): 0.9, FAR: 0.8, NEAR: 0.3})
    blacklist = Blacklist(radius_m=0.5)
    blacklist.add(FAR, 0.0, "no path")
    goal = policy(ROBOT, _frontiers([(1.55, 1.05), FAR, NEAR]), blacklist, 0.0)
    assert goal is not None and goal.xy == NEAR  # the best lies within delta_reached, the next is blocked
    blacklist.add(NEAR, 0.0, "no path")
    assert policy(ROBOT, _frontiers([(1.55, 1.05), FAR, NEAR]), blacklist, 0.0) is None


def _with_view_point(points, view_xy, ratio):
    frontiers = _frontiers(points)
    n = len(points)
    return FrontierTargets(
        np.vstack([frontiers.points_xy.reshape(-1, 2), [view_xy]]),
        np.append(frontiers.cluster_index, -1),
        np.append(frontiers.cluster_size, 50),
        np.append(np.full(n, np.nan), ratio),
    )


def test_nesy_scores_a_view_point_with_its_rooms_unviewed_share_as_s_unknown() -> None:
    policy, semantic, blacklist = _nesy()
    _set_vl(semantic, (6.05, 1.05), 0.8)
    # The view point (5 m away, S_VL 0.8) has nothing LiDAR-unknown around it; with its room 90 %
    # unviewed, S_unknown = 1 - exp(-3 * 0.9) and it beats the nearer frontier point.
    goal = policy(ROBOT, _with_view_point([NEAR], (6.05, 1.05), 0.9), blacklist, 0.0)
    assert goal is not None and goal.xy == (6.05, 1.05) and goal.kind == GoalSource.FRONTIER
    s_unknown = 1.0 - np.exp(-3.0 * 0.9)
    assert goal.terms["s_unknown"] == pytest.approx(s_unknown)
    assert goal.terms["view"] == 1.0
    d = np.hypot(5.05, 0.05)
    assert goal.score == pytest.approx(0.5 / (1.0 + d) + 0.8 * s_unknown)
    # A fully viewed room's share is 0: the view point then ranks by distance like any other.
    goal = policy(ROBOT, _with_view_point([NEAR], (6.05, 1.05), 0.0), blacklist, 0.0)
    assert goal is not None and goal.xy == NEAR and goal.terms["view"] == 0.0


def test_nesy_without_curiosity_leaves_view_points_on_s_vl_alone() -> None:
    policy, semantic, blacklist = _nesy(scoring=ScoringParams(use_distance=False, use_unknown=False))
    _set_vl(semantic, (6.05, 1.05), 0.5)
    goal = policy(ROBOT, _with_view_point([NEAR, FAR], (6.05, 1.05), 0.9), blacklist, 0.0)
    assert goal is not None and goal.xy == FAR and goal.score == pytest.approx(0.9)
    assert goal.terms["s_unknown"] == 1.0
