"""The view calibration: where an object above the cameras shows enough pixels for a caption."""

from sim.view_calibration import DISTANCES_M, Sample, captionable_share, pixels_by_distance

CAPTION_PX = 30


def _at(pixels: tuple[int, ...], distance_m: float) -> int:
    return pixels[DISTANCES_M.index(distance_m)]


def test_a_high_support_hides_its_object_from_close_by_and_shows_it_from_farther() -> None:
    # A 0.25 x 0.1 x 0.22 m object 0.12 m behind the edge of a 1.2 m shelf (spot cameras 0.6 m up).
    high = pixels_by_distance(1.2, 0.55, (0.25, 0.1, 0.22), 0.12)
    assert _at(high, 1.0) < CAPTION_PX and _at(high, 1.2) < CAPTION_PX
    assert _at(high, 1.6) >= CAPTION_PX
    # The same object on a 0.8 m table is seen best from close by and shrinks farther out.
    low = pixels_by_distance(0.8, 0.55, (0.25, 0.1, 0.22), 0.12)
    assert _at(low, 1.0) >= CAPTION_PX
    assert _at(low, 1.0) > _at(low, 1.6) > _at(low, 2.8)


def test_captionable_share_counts_only_objects_captionable_from_somewhere_in_the_band() -> None:
    n = len(DISTANCES_M)
    near_only = Sample(0.25, (40,) + (0,) * (n - 1))
    far_only = Sample(0.28, (0,) * (n - 1) + (35,))
    never = Sample(0.26, (10,) * n)
    other_band = Sample(0.65, (50,) * n)
    result = captionable_share([near_only, far_only, never, other_band], (0.2, 0.3), CAPTION_PX)
    assert result is not None
    count, shares = result
    assert count == 2
    assert shares[0] == 0.5 and shares[-1] == 0.5 and shares[3] == 0.0
    assert captionable_share([never], (0.2, 0.3), CAPTION_PX) is None
