import py_trees
import pytest

from trees.keys import BlackboardKeys, peek


def test_keys_live_under_the_mission_namespace() -> None:
    keys = BlackboardKeys.for_mission("m1")
    assert keys.goal == "/m1/goal"
    assert all(k.startswith("/m1/") for k in keys.all())
    assert len(set(keys.all())) == len(keys.all())


def test_two_missions_do_not_share_keys() -> None:
    a, b = BlackboardKeys.for_mission("a"), BlackboardKeys.for_mission("b")
    assert not set(a.all()) & set(b.all())


def test_bad_mission_id_is_rejected() -> None:
    with pytest.raises(ValueError, match="alphanumeric"):
        BlackboardKeys.for_mission("a/b")


def test_peek_reads_without_a_client() -> None:
    keys = BlackboardKeys.for_mission("peektest")
    assert peek(keys.goal) is None
    py_trees.blackboard.Blackboard.set(keys.goal, 42)
    try:
        assert peek(keys.goal) == 42
    finally:
        py_trees.blackboard.Blackboard.unset(keys.goal)
