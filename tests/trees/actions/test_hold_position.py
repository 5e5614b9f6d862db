from py_trees.common import Status

from trees.actions.hold_position import HoldPosition
from trees.fakes import tick_and_advance


def test_holds_still_for_its_duration_then_succeeds(make_ctx) -> None:
    ctx = make_ctx()
    leaf = HoldPosition(ctx, duration_s=1.0)
    statuses = [tick_and_advance(leaf, ctx, dt=0.25) for _ in range(5)]
    assert statuses == [Status.RUNNING] * 4 + [Status.SUCCESS]
    assert ctx.robot.stops == 1
