import numpy as np
import pytest

from memory.occupancy import GridUpdate
from memory.types import Pose2D
from trees.context import MapUpdateQueue, merge_updates, path_length


def _update(r0: int, r1: int, c0: int, c1: int, changed: list[tuple[int, int]]) -> GridUpdate:
    return GridUpdate(slice(r0, r1), slice(c0, c1), np.array(changed, dtype=np.int64).reshape(-1, 2))


def test_queue_fans_out_and_each_consumer_drains_its_own_backlog() -> None:
    q = MapUpdateQueue()
    q.subscribe("a")
    q.subscribe("b")
    u1, u2 = _update(0, 1, 0, 1, [(0, 0)]), _update(1, 2, 1, 2, [(1, 1)])
    q.push(u1, Pose2D(0, 0, 0))
    assert [u for u, _ in q.drain("a")] == [u1]
    q.push(u2, Pose2D(0, 0, 0))
    assert [u for u, _ in q.drain("a")] == [u2]
    assert [u for u, _ in q.drain("b")] == [u1, u2]
    assert q.drain("b") == []


def test_draining_an_unknown_consumer_fails_loudly() -> None:
    with pytest.raises(KeyError, match="never subscribed"):
        MapUpdateQueue().drain("nobody")


def test_merge_updates_unions_boxes_and_deduplicates_cells() -> None:
    merged = merge_updates([_update(2, 5, 3, 4, [(2, 3), (4, 3)]), _update(0, 3, 6, 9, [(2, 3), (0, 8)])])
    assert merged is not None
    assert (merged.rows, merged.cols) == (slice(0, 5), slice(3, 9))
    assert sorted(map(tuple, merged.changed.tolist())) == [(0, 8), (2, 3), (4, 3)]
    assert merge_updates([]) is None


def test_path_length() -> None:
    assert path_length(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]])) == pytest.approx(6.0)
    assert path_length(np.array([[1.0, 1.0]])) == 0.0
