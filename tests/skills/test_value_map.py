"""Tests of the VLFM-style value map: cone confidence and fusion by hand on a tiny grid."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.types import Pose2D
from skills.value_map import ValueMap, ValueMapParams

# 3 x 5 cells of 1 m at the origin; the camera sits at the centre of cell (1, 0), so a cell
# (r, c) lies at dx = c, dy = r - 1 from it.
CAMERA = (0.5, 1.5)
PARAMS = ValueMapParams(hfov_rad=math.pi / 2, max_range_m=3.2, decision_threshold=0.0)

# Facing +x, conf = cos^2(2 theta): theta = atan(1/2) -> cos(2 atan(1/2)) = 0.6 -> 0.36;
# theta = atan(1/3) -> 0.8^2 = 0.64; theta = pi/4 (cells (0, 1), (2, 1)) is the FoV edge -> 0;
# column 4 is 4 m away, beyond 3.2 m -> 0; the camera's own cell -> 1.
CONE_FACING_X = np.array(
    [
        [0.0, 0.0, 0.36, 0.64, 0.0],
        [1.0, 1.0, 1.0, 1.0, 0.0],
        [0.0, 0.0, 0.36, 0.64, 0.0],
    ]
)


def tiny(params: ValueMapParams = PARAMS) -> ValueMap:
    return ValueMap((3, 5), 1.0, (0.0, 0.0), params)


def full_grid_confidence(vm: ValueMap, pose: Pose2D) -> np.ndarray:
    """Oracle: the cone confidence computed over the whole grid, no bounding box."""
    p = vm.params
    r, c = np.mgrid[0 : vm.shape[0], 0 : vm.shape[1]]
    dx = vm.origin[0] + (c + 0.5) * vm.resolution - pose.x
    dy = vm.origin[1] + (r + 0.5) * vm.resolution - pose.y
    theta = np.angle(np.exp(1j * (np.arctan2(dy, dx) - pose.yaw)))
    half = p.hfov_rad / 2
    inside = (np.abs(theta) < half) & (np.hypot(dx, dy) <= p.max_range_m)
    return np.where(inside, np.cos(theta / half * np.pi / 2) ** 2, 0.0)


def test_first_update_sets_value_and_confidence() -> None:
    vm = tiny()
    vm.update(Pose2D(*CAMERA, 0.0), 0.5)
    assert np.allclose(vm.confidence, CONE_FACING_X)
    assert np.allclose(vm.values, np.where(CONE_FACING_X > 0, 0.5, 0.0))


def test_fusion_by_hand() -> None:
    vm = tiny()
    vm.update(Pose2D(*CAMERA, 0.0), 0.2)
    vm.update(Pose2D(*CAMERA, math.pi / 4), 0.8)
    # Cell (1, 1) lies on the new FoV edge: untouched.
    assert vm.values[1, 1] == pytest.approx(0.2) and vm.confidence[1, 1] == pytest.approx(1.0)
    # Cell (2, 2): old (0.2, 0.36); new theta = atan(1/2) - pi/4 = -atan(1/3) -> 0.64.
    # v = (0.36 * 0.2 + 0.64 * 0.8) / 1.0 = 0.584;  c = (0.36^2 + 0.64^2) / 1.0 = 0.5392
    assert vm.values[2, 2] == pytest.approx(0.584)
    assert vm.confidence[2, 2] == pytest.approx(0.5392)
    # Cell (2, 1): never seen before (edge of the first view), now theta = 0 -> takes the new view.
    assert vm.values[2, 1] == pytest.approx(0.8) and vm.confidence[2, 1] == pytest.approx(1.0)


def test_equal_views_average() -> None:
    vm = tiny()
    vm.update(Pose2D(*CAMERA, 0.0), 0.5)
    vm.update(Pose2D(*CAMERA, 0.0), 1.0)
    # Equal confidences: the value is the mean and the confidence stays (c^2 + c^2) / 2c = c.
    assert np.allclose(vm.values, np.where(CONE_FACING_X > 0, 0.75, 0.0))
    assert np.allclose(vm.confidence, CONE_FACING_X)


def test_decision_threshold_guards_confident_cells() -> None:
    # Second view from yaw -0.6 sees cell (1, 1) at theta = 0.6: conf cos^2(1.2) = 0.131303.
    guarded = tiny(ValueMapParams(hfov_rad=math.pi / 2, max_range_m=3.2, decision_threshold=0.35))
    open_ = tiny()
    for vm in (guarded, open_):
        vm.update(Pose2D(*CAMERA, 0.0), 0.2)
        vm.update(Pose2D(*CAMERA, -0.6), 0.8)
    assert guarded.values[1, 1] == pytest.approx(0.2) and guarded.confidence[1, 1] == pytest.approx(1.0)
    # (1 * 0.2 + 0.131303 * 0.8) / 1.131303 = 0.269638;  (1 + 0.131303^2) / 1.131303 = 0.899176
    assert open_.values[1, 1] == pytest.approx(0.2696381742)
    assert open_.confidence[1, 1] == pytest.approx(0.8991758948)


def test_max_confidence_fusion() -> None:
    vm = tiny(
        ValueMapParams(hfov_rad=math.pi / 2, max_range_m=3.2, decision_threshold=0.0, use_max_confidence=True)
    )
    vm.update(Pose2D(*CAMERA, 0.0), 0.2)
    vm.update(Pose2D(*CAMERA, math.pi / 4), 0.8)
    assert vm.values[2, 2] == pytest.approx(0.8) and vm.confidence[2, 2] == pytest.approx(0.64)
    assert vm.values[1, 2] == pytest.approx(0.2)  # conf 1 before, 0.36 now: kept


def test_visible_mask_limits_update() -> None:
    vm = tiny()
    mask = np.zeros((3, 5), dtype=bool)
    mask[1, :3] = True
    vm.update(Pose2D(*CAMERA, 0.0), 0.5, visible_mask=mask)
    assert np.allclose(vm.confidence, np.where(mask, CONE_FACING_X, 0.0))
    with pytest.raises(ValueError):
        vm.update(Pose2D(*CAMERA, 0.0), 0.5, visible_mask=np.ones((2, 2), dtype=bool))


def test_value_at_and_rank() -> None:
    vm = tiny()
    vm.update(Pose2D(*CAMERA, 0.0), 0.2)
    vm.update(Pose2D(*CAMERA, math.pi / 4), 0.8)
    pts = [[1.5, 1.5], [2.5, 2.5], [1.5, 2.5], [9.0, 9.0]]  # cells (1,1) 0.2, (2,2) 0.584, (2,1) 0.8, off
    assert np.allclose(vm.value_at(pts), [0.2, 0.584, 0.8, 0.0])
    assert vm.rank_frontiers(pts).tolist() == [2, 1, 0, 3]
    vm.reset()
    assert not vm.values.any() and not vm.confidence.any()


@settings(max_examples=40, deadline=None)
@given(st.floats(-3.0, 13.0), st.floats(-3.0, 11.0), st.floats(-7.0, 7.0), st.floats(0.2, 3.0))
def test_bounding_box_loses_no_cone_cell(x: float, y: float, yaw: float, hfov: float) -> None:
    vm = ValueMap((16, 20), 0.5, (0.0, 0.0), ValueMapParams(hfov_rad=hfov, max_range_m=3.0))
    vm.update(Pose2D(x, y, yaw), 1.0)
    assert np.allclose(vm.confidence, full_grid_confidence(vm, Pose2D(x, y, yaw)))
