import numpy as np

from memory.types import Pose2D
from skills.frontiers import FrontierTargets
from skills.selection import Blacklist
from trees.context import GoalSource
from trees.policies import ClosestFrontierPolicy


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
