"""Tests of sim.detector_plot: the face renderer, the crossover and a smoke run of the plot."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest

import sim.detector_plot as detector_plot
from sim.detector_plot import (
    SPOT_INTRINSICS,
    FacePlacement,
    crossover_distance,
    pair_curves,
    plot_curves,
    render_faces,
)
from sim.scenes import SceneObject, load_scene
from skills.embeddings import HashingEmbedder

BOX = SceneObject(
    id="box", label="box", position=(0.0, 0.0), size=(0.5, 0.2, 0.4), color=(1.0, 0.0, 0.0), z=0.4
)


def test_face_covers_the_hand_counted_pixels() -> None:
    # Front face at 2.9 m: columns with |u - 56| * 2.9 / 56 <= 0.25 are u = 52..60 (9 columns);
    # rows with 0.4 <= 0.6 - (v - 41) * 2.9 / 56 <= 0.8 are v = 38..44 (7 rows).
    frame = render_faces([FacePlacement(3, BOX, 3.0)])
    rows, cols = np.nonzero(frame.segmentation == 3)
    assert (rows.min(), rows.max(), cols.min(), cols.max()) == (38, 44, 52, 60)
    assert rows.size == 63
    assert np.all(frame.depth[frame.segmentation == 3] == pytest.approx(2.9))
    assert np.all(np.isinf(frame.depth[frame.segmentation == -1]))
    assert tuple(frame.rgb[41, 56]) == (191, 0, 0)  # red at the front-face shading 0.75
    assert frame.intrinsics == SPOT_INTRINSICS and frame.pitch == 0.0


def test_crossover_is_the_interpolated_first_overtaking() -> None:
    d = np.array([1.0, 2.0, 3.0, 4.0])
    target = np.array([0.9, 0.6, 0.4, 0.3])
    other = np.array([0.1, 0.4, 0.5, 0.2])
    # The gap 0.2 at 2 m becomes -0.1 at 3 m: zero at 2 + 0.2 / 0.3 m.
    assert crossover_distance(d, target, other) == pytest.approx(2.0 + 2.0 / 3.0)
    assert crossover_distance(d, target, target * 0.5) is None
    assert crossover_distance(d, target, target + 0.1) == 1.0


def test_plot_is_written(tmp_path: Path) -> None:
    objects = load_scene("apartment_1").objects
    distances = np.arange(1.0, 9.0, 2.0)
    curves = [
        pair_curves(objects, "rain boots", "rain boots", "sneakers", HashingEmbedder(), distances, 2),
        pair_curves(objects, "umbrella", "umbrella", "walking cane", HashingEmbedder(), distances, 2),
    ]
    assert curves[0].target_mean[0] > 0.7  # exact label close up, whatever the embedder
    out = plot_curves(curves, tmp_path / "img" / "curves.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_main_runs_quick_with_a_given_embedder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture
) -> None:
    monkeypatch.setattr(detector_plot, "shared_embedder", HashingEmbedder)
    out = tmp_path / "plot.png"
    with caplog.at_level(logging.INFO, logger="sim.detector_plot"):
        assert detector_plot.main(["--out", str(out), "--quick"]) == 0
    assert out.stat().st_size > 10_000
    assert "rain boots" in caplog.text and "crossover" in caplog.text
