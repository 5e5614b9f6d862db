"""Tests of sim.detector: the simulated open-vocabulary detector.

Geometry, determinism and degradation run on hand-made frames (``render_faces``) with the
hashing embedder; the semantic claims (look-alikes far away, targets close up) load MiniLM once
for the module; the last test renders with the pybullet camera when it is there.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from memory.types import CameraFrame
from sim.detector import (
    DetectorParams,
    SimulatedDetector,
    measure_color_name,
    nearest_color_name,
    object_description,
)
from sim.detector_plot import SPOT_INTRINSICS, FacePlacement, pair_curves, render_faces
from sim.scenes import SceneObject, css_color, load_scene
from skills.embeddings import EmbeddingUnavailable, HashingEmbedder, TextEmbedder, shared_embedder
from skills.instances import InstanceParams
from skills.perception import Detection, Detector


def make_object(
    label: str, color: str, size: tuple[float, float, float] = (0.3, 0.2, 0.4), **kw: object
) -> SceneObject:
    return SceneObject(
        id=label.replace(" ", "_"), label=label, position=(0.0, 0.0), size=size, color=css_color(color),
        color_name=color, **kw,  # type: ignore[arg-type]
    )


BOOTS = make_object("rain boots", "yellow", attributes=("rubber", "waterproof"))
MUG = make_object("coffee mug", "white", size=(0.1, 0.1, 0.12))
LAMP = make_object("desk lamp", "red", size=(0.2, 0.2, 0.5))
OBJECTS = (BOOTS, MUG, LAMP)
QUIET = DetectorParams(noise_sigma=0.0)


@pytest.fixture(scope="module")
def hashing() -> HashingEmbedder:
    return HashingEmbedder()


@pytest.fixture(scope="module")
def minilm() -> TextEmbedder:
    try:
        return shared_embedder()
    except EmbeddingUnavailable as error:
        pytest.skip(str(error))


def only(detections: list[Detection], prompt: str) -> Detection:
    matching = [d for d in detections if d.prompt == prompt]
    assert len(matching) == 1, matching
    return matching[0]


# ------------------------------------------------------------------------------- protocol, visibility


def test_is_a_detector_and_reports_only_visible_objects(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    assert isinstance(detector, Detector)
    frame = render_faces([FacePlacement(0, BOOTS, 1.5, 0.4), FacePlacement(2, LAMP, 1.5, -0.4)])
    found = detector.detect(frame, ["rain boots", "coffee mug", "desk lamp"])
    assert {d.prompt for d in found} == {"rain boots", "desk lamp"}  # the mug is not in the frame
    # Left of the heading (+y from a camera at the origin facing +x) is the boots.
    assert only(found, "rain boots").centre_xyz[1] > 0 > only(found, "desk lamp").centre_xyz[1]


def test_hidden_object_is_not_reported(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    big = replace(LAMP, size=(1.0, 0.2, 1.0))
    frame = render_faces([FacePlacement(0, BOOTS, 3.0), FacePlacement(2, big, 1.5)])  # lamp in front
    assert [d.prompt for d in detector.detect(frame, ["rain boots", "desk lamp"])] == ["desk lamp"]


def test_empty_inputs_and_bad_indices(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    frame = render_faces([FacePlacement(0, BOOTS, 1.5)])
    assert detector.detect(frame, []) == []
    assert detector.detect(render_faces([]), ["rain boots"]) == []
    with pytest.raises(ValueError, match="object 7"):
        detector.detect(render_faces([FacePlacement(7, BOOTS, 1.5)]), ["rain boots"])


def test_unrelated_prompt_is_below_the_floor(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    frame = render_faces([FacePlacement(0, BOOTS, 1.5)])
    assert detector.detect(frame, ["qqq zzz xxx"]) == []
    # By hand: blend w = (1.5 - 1) / 4 = 0.125, s = 0.875 * 1 + 0.125 * 0.76 = 0.97,
    # logistic(10 (0.97 - 0.78)) = 0.870; the face centre (1.4 m ahead, 0.4 m below the lens) is
    # 0.278 rad off axis: 1 - 0.3 (0.278 / 0.785)^2 = 0.962; range 1.456 m: exp(-1.456 / 30) = 0.953.
    expected = 0.870 * 0.962 * 0.953
    found = only(detector.detect(frame, ["rain boots"]), "rain boots")
    assert found.confidence == pytest.approx(expected, abs=0.005)


# ------------------------------------------------------------------------------- determinism, degradation


def test_deterministic_for_a_seed(hashing: HashingEmbedder) -> None:
    frames = [render_faces([FacePlacement(0, BOOTS, d)], t=0.5 * k) for k, d in enumerate((1.5, 3.0, 6.0))]

    def run(seed: int) -> list[list[Detection]]:
        detector = SimulatedDetector(OBJECTS, hashing, seed=seed)
        return [detector.detect(frame, ["rain boots", "boots"]) for frame in frames]

    assert run(3) == run(3)
    confidences = {seed: [d.confidence for ds in run(seed) for d in ds] for seed in (3, 4)}
    assert confidences[3] != confidences[4]  # the noise is seeded, and it is there


def test_confidence_degrades_with_distance(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    scores = []
    for distance in (1.0, 2.0, 3.0, 5.0, 8.0):
        found = detector.detect(render_faces([FacePlacement(0, BOOTS, distance)]), ["rain boots"])
        scores.append(only(found, "rain boots").confidence)
    assert all(a > b for a, b in itertools.pairwise(scores)), scores
    assert scores[0] > 0.75 and scores[-1] < 0.5


@settings(max_examples=30, deadline=None)
@given(
    st.floats(0.5, 14.0), st.floats(0.5, 14.0), st.floats(0.0, 0.78), st.floats(0.0, 0.78),
    st.integers(2, 500), st.integers(2, 500),
)
def test_target_confidence_is_monotone_in_every_degradation(
    d1: float, d2: float, a1: float, a2: float, n1: int, n2: int
) -> None:
    detector = SimulatedDetector(OBJECTS, HashingEmbedder(), QUIET)
    hfov = SPOT_INTRINSICS.hfov
    near, far = sorted((d1, d2))
    centre, edge = sorted((a1, a2))
    small, large = sorted((n1, n2))
    base = detector.confidence("rain boots", 0, near, centre, large, hfov)
    assert detector.confidence("rain boots", 0, far, centre, large, hfov) <= base + 1e-12
    assert detector.confidence("rain boots", 0, near, edge, large, hfov) <= base + 1e-12
    assert detector.confidence("rain boots", 0, near, centre, small, hfov) <= base + 1e-12


def test_confidence_degrades_off_the_optical_axis(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    scores = []
    for angle in (0.0, 0.35, 0.7):  # radians, at the same 2 m range
        place = FacePlacement(0, BOOTS, 2.0 * math.cos(angle), 2.0 * math.sin(angle))
        found = only(detector.detect(render_faces([place]), ["rain boots"]), "rain boots")
        scores.append(found.confidence)
    assert scores[0] > scores[1] > scores[2]
    # The model's own factor at the edge of the 90 degree view: 1 - 0.3 (0.7 / 0.785)^2 = 0.76.
    assert scores[2] / scores[0] == pytest.approx(1 - 0.3 * (0.7 / (math.pi / 4)) ** 2, abs=0.05)


def test_tiny_masks_and_far_objects_are_not_detected(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    speck = replace(MUG, size=(0.01, 0.01, 0.01))
    assert detector.detect(render_faces([FacePlacement(1, speck, 3.0)]), ["coffee mug"]) == []
    wall = replace(LAMP, size=(4.0, 0.2, 2.0))
    assert detector.detect(render_faces([FacePlacement(2, wall, 16.0)]), ["desk lamp"]) == []  # > 15 m


# ------------------------------------------------------------------------------- geometry, caption


def test_centre_and_region_are_back_projected_from_depth(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    eye, yaw = (2.0, 1.0, 0.6), 0.7
    lamp = replace(LAMP, z=0.2)
    frame = render_faces([FacePlacement(2, lamp, 3.0, 0.5)], position=eye, yaw=yaw, t=4.0, name="left")
    found = only(detector.detect(frame, ["desk lamp"]), "desk lamp")
    # The front face's centre: 3.0 - 0.1 m ahead, 0.5 m to the left, halfway up (0.2 + 0.25 m).
    forward, left = 2.9, 0.5
    expected = (
        eye[0] + forward * math.cos(yaw) - left * math.sin(yaw),
        eye[1] + forward * math.sin(yaw) + left * math.cos(yaw),
        0.45,
    )
    np.testing.assert_allclose(found.centre_xyz, expected, atol=0.04)  # under a pixel at 3 m
    assert found.distance_m == pytest.approx(math.dist(eye, expected), abs=0.04)
    assert found.region.bearing_rad == pytest.approx(yaw + math.atan2(left, forward), abs=0.01)
    assert found.region.sigma_rad == 0.1 and found.region.alpha == found.confidence
    assert (found.camera, found.t) == ("left", 4.0)
    r0, c0, r1, c1 = found.bbox
    assert found.pixel_count == (r1 - r0) * (c1 - c0) == int((frame.segmentation == 2).sum())


def test_caption_only_close_up_with_the_rendered_colour_and_height(hashing: HashingEmbedder) -> None:
    detector = SimulatedDetector(OBJECTS, hashing, QUIET)
    close = only(detector.detect(render_faces([FacePlacement(0, BOOTS, 1.5)]), ["rain boots"]), "rain boots")
    assert close.caption.startswith("yellow rain boots (rubber, waterproof), about 0.4")
    assert close.attributes["color"] == "yellow" and close.attributes["label"] == "rain boots"
    assert float(close.attributes["height_m"]) == pytest.approx(0.4, abs=0.03)
    far = only(detector.detect(render_faces([FacePlacement(0, BOOTS, 4.0)]), ["rain boots"]), "rain boots")
    assert far.caption == "" and far.attributes == {}


@pytest.mark.parametrize(
    "color", ["yellow", "gold", "white", "black", "red", "navy", "forestgreen", "royalblue", "orange", "tan"]
)
def test_measured_colour_is_the_rendered_colour(hashing: HashingEmbedder, color: str) -> None:
    box = make_object("box", color)
    detector = SimulatedDetector([box], hashing, QUIET)
    found = only(detector.detect(render_faces([FacePlacement(0, box, 1.2)]), ["box"]), "box")
    assert found.attributes["color"] == nearest_color_name(css_color(color))


def test_colour_measurement_undoes_the_shading() -> None:
    # Side faces drawn at 0.6 and front faces at 0.75 of yellow both read as yellow.
    pixels = np.array([[153, 153, 0]] * 10 + [[191, 191, 0]] * 11, dtype=np.uint8)
    assert measure_color_name(pixels, 0.7) == "yellow"
    assert measure_color_name(np.array([[96, 0, 0]], dtype=np.uint8), 0.7) == "maroon"
    assert nearest_color_name(css_color("gold")) == "yellow"


@pytest.mark.parametrize("grey", ["silver", "darkgray", "lightgray", "gray", "white", "dimgray"])
def test_a_neutral_grey_reads_as_a_neutral_colour(grey: str) -> None:
    # A silver bottle drawn at 132/255 (0.52 = 0.75 x 0.7 shading) once read as "tan": the
    # nearest palette entry to a light neutral was a brownish one.
    level = css_color(grey)[0]
    pixels = np.full((50, 3), round(255 * level * 0.7), dtype=np.uint8)
    assert measure_color_name(pixels, 0.7) in {"black", "gray", "silver", "white"}
    assert measure_color_name(np.full((50, 3), 132, dtype=np.uint8), 0.7) == "silver"


def test_description_names_colour_label_and_attributes() -> None:
    assert object_description(BOOTS) == "yellow rain boots, rubber, waterproof"
    rgb_only = replace(MUG, color=(0.0, 0.0, 0.5), color_name=None)
    assert object_description(rgb_only) == "navy coffee mug"


# ------------------------------------------------------------------------------- semantics (MiniLM)


def test_lookalike_outscores_the_target_far_away_but_not_close_up(minilm: TextEmbedder) -> None:
    objects = load_scene("apartment_1").objects
    distances = np.array([1.5, 2.5, 6.0, 7.0])
    for prompt, lookalike in (("rain boots", "sneakers"), ("umbrella", "walking cane")):
        curves = pair_curves(objects, prompt, prompt, lookalike, minilm, distances, seeds=16)
        target, other = curves.target_mean, curves.lookalike_mean
        assert target[0] > 0.75 and target[0] > other[0] + 0.5, prompt  # close up the target wins clearly
        assert target[1] > other[1], prompt
        assert other[2] > target[2] and other[3] > target[3], prompt  # far away the look-alike wins
        assert curves.crossover_m is not None and 2.5 < curves.crossover_m < 6.0, prompt


def test_documented_crossovers_of_the_noise_free_model(minilm: TextEmbedder) -> None:
    """docs/perception.md: rain boots/sneakers cross at 3.9 m, umbrella/walking cane at 4.7 m."""
    objects = load_scene("apartment_1").objects
    distances = np.arange(1.0, 8.0, 0.1)
    boots = pair_curves(objects, "rain boots", "rain boots", "sneakers", minilm, distances, 1, QUIET)
    umbrella = pair_curves(objects, "umbrella", "umbrella", "walking cane", minilm, distances, 1, QUIET)
    jacket = pair_curves(objects, "rain jacket", "rain jacket", "leather jacket", minilm, distances, 1, QUIET)
    assert boots.crossover_m == pytest.approx(3.9, abs=0.1)
    assert umbrella.crossover_m == pytest.approx(4.7, abs=0.1)
    assert jacket.crossover_m is None  # MiniLM finds the rain jacket the more typical jacket
    assert np.all(jacket.target_mean[:10] > jacket.lookalike_mean[:10] + 0.3)


def test_a_far_glimpse_of_the_target_passes_the_instance_threshold(minilm: TextEmbedder) -> None:
    """skills.instances: the default tau_det sits below a far (category-only) glimpse of the true
    target, so IBTP draws the robot to it; 12 m is the documented reach."""
    tau = InstanceParams().tau_det
    detector = SimulatedDetector(load_scene("apartment_1").objects, minilm, params=QUIET)
    index = next(k for k, o in enumerate(detector.objects) if o.label == "umbrella")
    hfov = math.radians(90.0)
    assert detector.confidence("umbrella", index, 10.0, 0.0, 500, hfov) > tau
    assert detector.confidence("umbrella", index, 12.0, 0.0, 500, hfov) > tau - 0.01
    assert detector.confidence("umbrella", index, 15.5, 0.0, 500, hfov) < tau  # past max range: 0


def test_prompts_map_to_their_shape_category(minilm: TextEmbedder) -> None:
    detector = SimulatedDetector(load_scene("apartment_1").objects, minilm)
    assert detector.prompt_terms("rain boots").category == "footwear"
    assert detector.prompt_terms("rain jacket").category == "outerwear"
    assert detector.prompt_terms("umbrella").category == "stick"


# ------------------------------------------------------------------------------- the pybullet camera


def test_with_the_simulator_camera(hashing: HashingEmbedder) -> None:
    sensors = pytest.importorskip("sim.sensors")
    from memory.types import Pose2D
    from sim.profiles import get_profile
    from sim.scenes import Scene
    from sim.world import SimWorld

    boots = replace(BOOTS, position=(2.0, 0.3))
    mug = replace(MUG, position=(2.0, -0.4))
    hidden = replace(LAMP, position=(-2.0, 0.0))  # behind the camera
    scene = Scene(name="detector-test", kind="outdoor", bounds=(-4.0, -3.0, 6.0, 3.0), start=(0.0, 0.0, 0.0),
                  objects=(boots, mug, hidden))
    with SimWorld(scene) as world:
        camera = sensors.Camera(world, get_profile("rover").cameras[0], mount_radius_m=0.3)
        frame: CameraFrame = camera.render(Pose2D(0.0, 0.0, 0.0), t=1.0)
    detector = SimulatedDetector(scene.objects, hashing, QUIET)
    found = detector.detect(frame, ["rain boots", "coffee mug", "desk lamp"])
    assert {d.prompt for d in found} == {"rain boots", "coffee mug"}
    seen = only(found, "rain boots")
    # The centre lies on the boots' near face (x = 1.9), about halfway up, 0.3 m to the left.
    np.testing.assert_allclose(seen.centre_xyz, (1.9, 0.3, 0.2), atol=0.08)
    assert seen.attributes["color"] == "yellow"
    assert float(seen.attributes["height_m"]) == pytest.approx(0.4, abs=0.05)
    assert only(found, "coffee mug").attributes["color"] == "white"
