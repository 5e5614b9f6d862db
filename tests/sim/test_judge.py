"""The episode judge: found and false reports by hand, line of sight, failure causes, SPL by hand."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sim.judge import (
    JudgeParams,
    Report,
    episode_shortest_path_m,
    judge_episode,
    shortest_tour,
    shortest_tour_m,
    sight_raster,
)
from sim.scenes import Scene, scene_from_dict
from sim.tasks import EpisodeSpec, builtin_suite_names, episode_scene, load_suite


def obj(oid: str, x: float, y: float, size: float, color: str = "red") -> dict[str, Any]:
    """An object entry of a scene document: a ``size`` metre cube labelled after its id."""
    return {"id": oid, "label": oid.rsplit("_", 1)[0], "position": [x, y], "size": [size] * 3, "color": color}


# A 10 m x 6 m room split by a wall at x = 5 (open above y = 4.5), a table holding a book and a
# cabinet hiding a vase from the west.
ROOM: dict[str, Any] = {
    "name": "judge_room",
    "kind": "indoor",
    "bounds": [0.0, 0.0, 10.0, 6.0],
    "start": [1.0, 1.0, 0.0],
    "walls": [[5.0, 0.0, 5.0, 4.5]],
    "furniture": [
        {"label": "table", "box": [1.5, 4.0, 2.5, 5.0], "height": 0.7},
        {"label": "cabinet", "box": [3.0, 2.0, 3.4, 3.0], "height": 1.5},
    ],
    "objects": [
        obj("ball_1", 4.0, 1.0, 0.2),
        obj("ball_2", 6.0, 1.0, 0.2, "blue"),
        obj("cup_1", 8.0, 1.0, 0.1, "white"),
        obj("book_1", 2.0, 4.5, 0.15, "navy"),
        obj("vase_1", 3.9, 2.5, 0.15, "green"),
    ],
}


@pytest.fixture(scope="module")
def room() -> Scene:
    return scene_from_dict(ROOM, source="judge_room.yaml")


def spec(*targets: str, limit: float = 600.0) -> EpisodeSpec:
    return EpisodeSpec(suite="test", episode_id="e", scene="judge_room", scene_name="judge_room",
                       instruction="find it", targets=targets, time_limit_s=limit, success_radius_m=1.5)


def at(x: float, y: float, t: float = 10.0, what: str = "thing") -> Report:
    return Report(target=what, node_id=None, robot_pose=(x, y, 0.0), t=t)


def judge(scene: Scene, episode: EpisodeSpec, reports: list[Report], seen: set[str] | None = None,
          time_s: float = 100.0, path_m: float = 10.0, **kwargs: Any) -> Any:
    every = {o.id for o in scene.objects}
    return judge_episode(scene, episode, reports, every if seen is None else seen, path_m, time_s, **kwargs)


# ---------------------------------------------------------------------------------------------
# Reports
# ---------------------------------------------------------------------------------------------


def test_report_within_radius_and_in_view_finds_the_target(room: Scene) -> None:
    verdict = judge(room, spec("ball_1"), [at(3.0, 1.0)], time_s=150.0)
    assert verdict.success
    assert verdict.matched == {"ball_1": "ball_1"}
    assert (verdict.targets_found, verdict.false_reports, verdict.failure_cause) == (1, 0, None)
    assert verdict.mtur == pytest.approx(150.0 / 600.0)


def test_report_behind_a_wall_is_not_found(room: Scene) -> None:
    # 1.4 m from ball_2, but the wall at x = 5 is in between.
    behind = judge(room, spec("ball_2"), [at(4.6, 1.0)])
    assert not behind.success
    assert (behind.targets_found, behind.false_reports) == (0, 1)
    assert behind.failure_cause == "false_report"
    # The same distance on the near side of the wall counts.
    assert judge(room, spec("ball_2"), [at(7.4, 1.0)]).success


def test_report_at_the_wrong_object_is_a_false_report(room: Scene) -> None:
    verdict = judge(room, spec("cup"), [at(3.0, 1.0, what="cup")])
    assert (verdict.success, verdict.targets_found, verdict.false_reports) == (False, 0, 1)
    assert verdict.failure_cause == "false_report"


def test_label_target_accepts_any_instance(room: Scene) -> None:
    verdict = judge(room, spec("ball"), [at(6.8, 1.0)])
    assert verdict.success
    assert verdict.matched == {"ball": "ball_2"}


def test_success_radius_is_inclusive_and_measured_to_the_footprint(room: Scene) -> None:
    # ball_1 is a 0.2 m cube at (4.0, 1.0): its west face is at x = 3.9.
    assert judge(room, spec("ball_1"), [at(2.4, 1.0)]).success  # exactly 1.5 m from the face
    assert not judge(room, spec("ball_1"), [at(2.39, 1.0)]).success  # 1.51 m


def test_a_long_object_is_reached_from_beside_its_end() -> None:
    # A 2 m rod turned 90 degrees lies along y from 1.0 to 3.0 at x = 7.0; from (7.0, 4.3) its
    # centre is 2.3 m away but its north end 1.3 m: the report counts.
    doc = {**ROOM, "objects": [{"id": "rod_1", "label": "rod", "position": [7.0, 2.0], "size": [2.0, 0.05, 0.05],
                                "yaw": math.pi / 2, "color": "black"}]}
    scene = scene_from_dict(doc, source="rod_room.yaml")
    assert judge(scene, spec("rod"), [at(7.0, 4.3)]).success
    assert not judge(scene, spec("rod"), [at(7.0, 4.6)]).success  # 1.6 m from the end
    # The SPL reference stop is the qualifying cell nearest the centre: never farther than for a
    # small box at the rod's centre (the cell nearest the rod's footprint would hug its side).
    box = {**doc, "objects": [obj("rod_1", 7.0, 2.0, 0.05)]}
    to_rod = shortest_tour_m(scene, ("rod_1",), 1.5)
    to_box = shortest_tour_m(scene_from_dict(box, source="box_room.yaml"), ("rod_1",), 1.5)
    assert to_rod is not None and to_box is not None and to_rod <= to_box + 1e-9


def test_furniture_blocks_sight_but_not_the_furniture_an_object_stands_on(room: Scene) -> None:
    # The book lies on the table: seen across the table's own cells.
    assert judge(room, spec("book"), [at(2.0, 3.3)]).success
    # The cabinet stands between (2.6, 2.5) and the vase, 1.3 m away.
    assert judge(room, spec("vase"), [at(2.6, 2.5)]).false_reports == 1
    assert judge(room, spec("vase"), [at(3.9, 1.5)]).success


def test_sight_raster_directly(room: Scene) -> None:
    sight = sight_raster(room, 0.05)
    ball_2 = next(o for o in room.objects if o.id == "ball_2")
    assert not sight.in_sight(4.6, 1.0, ball_2)
    assert sight.in_sight(4.6, 5.2, ball_2) is False  # over the wall's end: still the wall at x = 5
    assert sight.in_sight(5.5, 5.0, ball_2)
    assert sight_raster(room, 0.05) is sight  # cached per scene geometry


def test_a_second_report_of_a_found_target_is_a_false_report(room: Scene) -> None:
    verdict = judge(room, spec("ball_1"), [at(3.0, 1.0, t=5.0), at(3.1, 1.0, t=6.0)])
    assert (verdict.targets_found, verdict.false_reports, verdict.success) == (1, 1, False)
    assert verdict.failure_cause == "false_report"


def test_one_report_counts_for_one_target_preferring_the_named_one(room: Scene) -> None:
    # From (3.9, 1.6) both ball_1 (0.61 m) and the vase (0.9 m) are in view and in range.
    named = judge(room, spec("ball_1", "vase"), [at(3.9, 1.6, t=1.0, what="vase")])
    assert named.matched == {"vase": "vase_1"}
    unnamed = judge(room, spec("ball_1", "vase"), [at(3.9, 1.6, t=1.0)])
    assert unnamed.matched == {"ball_1": "ball_1"}  # the nearer object
    claimed = Report("thing", None, (3.9, 1.6, 0.0), 1.0, object_xy=(3.9, 2.4))
    assert judge(room, spec("ball_1", "vase"), [claimed]).matched == {"vase": "vase_1"}
    both = judge(room, spec("ball_1", "vase"), [at(3.9, 1.6, t=1.0), at(3.9, 1.6, t=2.0)])
    assert both.success and both.matched == {"ball_1": "ball_1", "vase": "vase_1"}


@settings(max_examples=20, deadline=None)
@given(st.permutations([0, 1, 2]))
def test_verdict_does_not_depend_on_report_order(order: list[int]) -> None:
    scene = scene_from_dict(ROOM, source="judge_room.yaml")
    reports = [at(3.0, 1.0, t=1.0), at(7.4, 1.0, t=2.0), at(2.6, 2.5, t=3.0)]
    verdict = judge(scene, spec("ball", "cup", "vase"), [reports[i] for i in order])
    # ball_1 from (3, 1); the cup 0.6 m from (7.4, 1); the vase hidden by the cabinet from (2.6, 2.5).
    assert verdict.matched == {"ball": "ball_1", "cup": "cup_1"}
    assert (verdict.targets_found, verdict.false_reports) == (2, 1)


# ---------------------------------------------------------------------------------------------
# Failure causes
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("seen", "time_s", "executive", "cause"),
    [
        (set(), 100.0, None, "never_saw_target"),
        (set(), 600.0, None, "never_saw_target"),  # never seen says more than timeout
        ({"ball_1"}, 100.0, None, "saw_but_not_reported"),
        ({"ball_1"}, 600.0, None, "timeout"),
        ({"ball_1"}, 100.0, "timeout", "timeout"),
        ({"ball_1"}, 100.0, "stuck", "stuck"),
        (set(), 600.0, "planner_failure", "planner_failure"),
        ({"ball_1"}, 100.0, "exception:root/explore/select", "exception:root/explore/select"),
    ],
)
def test_failure_causes(
    room: Scene, seen: set[str], time_s: float, executive: str | None, cause: str
) -> None:
    verdict = judge(room, spec("ball_1"), [], seen=seen, time_s=time_s, executive_cause=executive)
    assert not verdict.success
    assert verdict.failure_cause == cause
    assert verdict.mtur == 1.0


def test_a_label_target_is_seen_when_any_instance_was(room: Scene) -> None:
    verdict = judge(room, spec("ball"), [], seen={"ball_2"})
    assert verdict.failure_cause == "saw_but_not_reported"


def test_false_report_beats_never_saw_but_not_an_executive_cause(room: Scene) -> None:
    wrong = [at(3.0, 1.0)]
    assert judge(room, spec("cup"), wrong, seen=set()).failure_cause == "false_report"
    assert judge(room, spec("cup"), wrong, seen=set(), executive_cause="reasoner_failure").failure_cause == (
        "reasoner_failure"
    )


def test_a_report_after_the_limit_counts_for_nothing(room: Scene) -> None:
    verdict = judge(room, spec("ball_1", limit=300.0), [at(3.0, 1.0, t=301.0)], time_s=301.0)
    assert (verdict.success, verdict.targets_found, verdict.false_reports, verdict.late_reports) == (
        False, 0, 0, 1
    )
    assert verdict.failure_cause == "timeout"


def test_record_fields_fit_the_episode_schema(room: Scene) -> None:
    fields = judge(room, spec("ball_1"), [at(3.0, 1.0)], path_m=4.0).record_fields()
    assert set(fields) == {"success", "targets_total", "targets_found", "false_reports", "shortest_path_m",
                           "spl", "mtur", "failure_cause"}
    assert fields["success"] is True and fields["targets_total"] == 1


# ---------------------------------------------------------------------------------------------
# SPL
# ---------------------------------------------------------------------------------------------

# An open field, no walls; 0.1 m objects centred in cells on row 50 (y = 5.05), the start on row 49.
# With a zero robot radius each object is reached at the cell just south of it, on row 49, so every
# leg runs straight along row 49 and its length is the column difference times 0.1 m.
FIELD: dict[str, Any] = {
    "name": "spl_field",
    "kind": "outdoor",
    "bounds": [0.0, 0.0, 20.0, 10.0],
    "start": [1.05, 4.95, 0.0],
    "objects": [
        obj("near_1", 5.05, 5.05, 0.1),
        obj("far_1", 15.05, 5.05, 0.1),
        obj("crate_1", 9.05, 5.05, 0.1, "tan"),
        obj("crate_2", 3.05, 5.05, 0.1, "tan"),
    ],
}
POINT_ROBOT = JudgeParams(robot_radius_m=0.0)


@pytest.mark.parametrize(
    ("targets", "metres"),
    [
        (("near",), 4.0),  # columns 10 -> 50
        (("far", "near"), 14.0),  # near first (4 m) then far (10 m); far first would be 24 m
        (("crate",), 2.0),  # the nearer crate
        (("near", "crate"), 4.0),  # crate_2 on the way to near; crate_1 would cost 8 m more
    ],
)
def test_shortest_tour_tries_orders_and_instances(targets: tuple[str, ...], metres: float) -> None:
    field = scene_from_dict(FIELD, source="field.yaml")
    assert shortest_tour_m(field, targets, 1.5, POINT_ROBOT) == pytest.approx(metres, abs=1e-9)


@pytest.mark.parametrize(
    ("targets", "visits"),
    [
        (("far", "near"), ["near_1", "far_1"]),  # the order is the tour's, not the targets'
        (("near", "crate"), ["crate_2", "near_1"]),  # the crate on the way, not crate_1
        (("crate",), ["crate_2"]),
    ],
)
def test_shortest_tour_gives_its_stops_in_visiting_order(targets: tuple[str, ...], visits: list[str]) -> None:
    field = scene_from_dict(FIELD, source="field.yaml")
    tour = shortest_tour(field, targets, 1.5, POINT_ROBOT)
    assert tour is not None
    assert [stop.object_id for stop in tour.stops] == visits
    assert tour.length_m == shortest_tour_m(field, targets, 1.5, POINT_ROBOT)
    for stop in tour.stops:
        assert math.dist(stop.reach_xy, stop.object_xy) <= 1.5
        assert stop.target in targets


def test_shortest_tour_goes_around_a_wall() -> None:
    doc = dict(FIELD, start=[4.05, 4.95, 0.0], walls=[{"segment": [10.0, 0.0, 10.0, 8.0], "thickness": 0.1}])
    scene = scene_from_dict(doc, source="wall.yaml")
    length = shortest_tour_m(scene, ("far",), 1.5, POINT_ROBOT)
    assert length is not None
    # Around the wall's end at (10, 8) to the cell south of far_1 at (15.05, 4.95): a leg up to the
    # wall's west corner, across its 0.1 m thickness, a leg down. The straight line would be 11 m.
    around = math.hypot(5.9, 3.05) + 0.1 + math.hypot(5.0, 3.05)
    assert around <= length <= around * 1.03


def test_a_target_no_reachable_cell_sees_has_no_shortest_path() -> None:
    box = [[14.0, 4.0, 16.0, 4.0], [16.0, 4.0, 16.0, 6.0], [16.0, 6.0, 14.0, 6.0], [14.0, 6.0, 14.0, 4.0]]
    scene = scene_from_dict(dict(FIELD, walls=box), source="boxed.yaml")
    assert shortest_tour_m(scene, ("far",), 1.5, POINT_ROBOT) is None
    assert shortest_tour_m(scene, ("near",), 1.5, POINT_ROBOT) == pytest.approx(4.0)


def test_spl_is_shortest_over_taken(room: Scene) -> None:
    episode = spec("ball_1")
    shortest = episode_shortest_path_m(room, episode)
    assert shortest is not None and 1.5 < shortest < 3.0  # (1, 1) to within reach of (4, 1)
    verdict = judge(room, episode, [at(3.0, 1.0)], path_m=2 * shortest)
    assert verdict.shortest_path_m == pytest.approx(shortest)
    assert verdict.spl == pytest.approx(0.5)
    assert judge(room, episode, [at(3.0, 1.0)], path_m=0.5 * shortest).spl == pytest.approx(1.0)
    assert judge(room, episode, [], path_m=shortest).spl == 0.0


def test_every_builtin_episode_has_a_finite_shortest_tour() -> None:
    for name in builtin_suite_names():
        for episode in load_suite(name).episodes:
            length = episode_shortest_path_m(episode_scene(episode), episode)
            assert length is not None and 0.0 < length < 200.0, episode.episode_id
