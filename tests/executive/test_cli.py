import pytest

from executive.cli import build_parser, main


def test_bad_scene_is_one_clear_line_and_exit_2(capsys) -> None:
    assert main(["run", "--scene", "no_such_scene", "--viz", "none"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vlnav run:") and "no_such_scene" in err


def test_targets_without_an_instruction_are_refused_clearly(capsys) -> None:
    assert main(["run", "--scene", "apartment_1", "--targets", "umbrella", "--viz", "none"]) == 2
    assert "instruction" in capsys.readouterr().err


def test_tree_command_writes_the_file(tmp_path, capsys) -> None:
    out = tmp_path / "t.txt"
    assert main(["tree", "--out", str(out)]) == 0
    assert "FollowPath" in out.read_text()


def test_parser_knows_the_design_commands_and_options() -> None:
    args = build_parser().parse_args(
        ["run", "--scene", "office", "--robot", "rover", "--seed", "4", "--viz", "none"]
    )
    assert (args.scene, args.robot, args.seed, args.viz, args.method) == (
        "office",
        "rover",
        4,
        "none",
        None,  # vlnav with an instruction, frontier exploration without
    )
    for command in ("bench", "ros", "sim-ros", "tree"):
        assert build_parser().parse_args([command, *_required(command)]).command == command
    with pytest.raises(SystemExit):
        build_parser().parse_args(["run"])


def _required(command: str) -> list[str]:
    return {
        "bench": ["tiamat-indoor", "--methods", "vlnav", "--out", "x"],
        "sim-ros": ["--scene", "a"],
        "tree": ["--out", "t.txt"],
    }.get(command, [])
