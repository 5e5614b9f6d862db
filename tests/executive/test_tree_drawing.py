import pytest

from executive.tree_drawing import draw_tree_file


@pytest.mark.parametrize("suffix", [".txt", ".dot", ".svg", ".png"])
def test_draws_the_exploration_tree_in_every_format(tmp_path, suffix) -> None:
    out = tmp_path / f"tree{suffix}"
    draw_tree_file("apartment_1", "", out)
    assert out.stat().st_size > 100
    if suffix == ".txt":
        lines = out.read_text().splitlines()
        assert lines[0] == "[→] Explore"
        assert any("FollowPath" in line for line in lines)
    if suffix == ".svg":
        assert "<svg" in out.read_text()


def test_unknown_format_is_a_clear_error(tmp_path) -> None:
    with pytest.raises(ValueError, match=r"unknown tree format '\.gif'"):
        draw_tree_file("apartment_1", "", tmp_path / "tree.gif")
