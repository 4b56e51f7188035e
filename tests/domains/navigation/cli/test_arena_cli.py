"""The ``currigen arena`` command group, through click's CliRunner."""

from click.testing import CliRunner

from currigen.domains.navigation.arena import dump_arenas, load_builtin, parse_grid
from currigen.domains.navigation.cli.arena import arena

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def run(*args: str):
    return CliRunner().invoke(arena, list(args))


def test_check_builtin_prints_one_ok_line_per_arena_and_exits_zero():
    result = run("check", "builtin:expert")
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert len(lines) == 8 and all(line.startswith("OK builtin:expert: ") for line in lines)


def test_check_bad_file_prints_every_problem_with_its_line_number_and_exits_two(tmp_path):
    good = load_builtin("expert")[0]
    path = tmp_path / "bad.txt"
    path.write_text(dump_arenas([good]) + "# comment\nbroken eee|eee\n")
    result = run("check", str(path))
    assert result.exit_code == 2
    assert f"{path}:3: arena 'broken' is invalid" in result.output
    assert f"{path}:3:   - the grid has 2 rows" in result.output
    assert "Traceback" not in result.output


def test_check_missing_file_reports_what_was_tried_without_a_traceback(tmp_path):
    result = run("check", str(tmp_path / "none.txt"), "builtin:test")
    assert result.exit_code == 2
    assert "does not exist (tried" in result.output
    assert "OK builtin:test: test_pillars" in result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)


def test_check_unknown_builtin_lists_the_valid_names():
    result = run("check", "builtin:nope")
    assert result.exit_code == 2
    assert "choose one of expert, classic, test" in result.output


def test_show_writes_a_png(tmp_path):
    out = tmp_path / "classic.png"
    result = run("show", "builtin:classic", "--out", str(out), "--ncols", "3", "--dpi", "40")
    assert result.exit_code == 0, result.output
    assert out.read_bytes().startswith(PNG_MAGIC)
    assert "wrote 6 arenas" in result.output


def test_show_bad_file_fails_with_a_message_and_no_png(tmp_path):
    path = tmp_path / "bad.txt"
    path.write_text("x eee\n")
    out = tmp_path / "x.png"
    result = run("show", str(path), "--out", str(out))
    assert result.exit_code == 2 and "bad line" in result.output
    assert not out.exists()


def test_list_shows_every_builtin_set_and_its_arenas():
    result = run("list")
    assert result.exit_code == 0
    for name in ("expert", "classic", "test"):
        assert f"builtin:{name} (" in result.output
    assert "  maze " in result.output and "  snake " in result.output


def test_repair_prints_the_changes_and_a_valid_grid():
    result = run("repair", "sWw|eEt", "--name", "fixed")
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert lines[0] == "- converted the grid to lowercase"
    name, grid = lines[-1].split()
    assert name == "fixed" and parse_grid(grid).target_cell == (1, 2)


def test_the_main_cli_dispatches_to_the_arena_group():
    from currigen.cli.main import cli

    result = CliRunner().invoke(cli, ["arena", "list"])
    assert result.exit_code == 0 and "builtin:expert" in result.output


def test_random_writes_an_arena_file_that_check_accepts_and_repeats_for_the_same_seed(tmp_path):
    first, second = tmp_path / "a.txt", tmp_path / "b.txt"
    for out in (first, second):
        result = run("random", "--kind", "maze", "--difficulty", "0.7", "--n", "5",
                     "--seed", "3", "--out", str(out))  # fmt: skip
        assert result.exit_code == 0, result.output
        assert "wrote 5 maze arenas (difficulty 0.7)" in result.output
    assert first.read_text() == second.read_text()
    check = run("check", str(first))
    assert check.exit_code == 0 and check.output.count("OK ") == 5
    assert "maze_1" in check.output and "maze_5" in check.output


def test_random_without_out_prints_the_arena_file_to_standard_output():
    result = run("random", "--kind", "any", "--n", "3", "--seed", "1", "--prefix", "mix")
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert lines[0].startswith("# currigen arena random --kind any")
    assert [line.split()[0] for line in lines[1:]] == ["mix_1", "mix_2", "mix_3"]
    assert all(parse_grid(line.split()[1]) for line in lines[1:])


def test_random_refuses_an_unknown_kind_or_difficulty_with_usage_status():
    bad_kind = run("random", "--kind", "swamp")
    assert bad_kind.exit_code == 2 and "'swamp' is not one of" in bad_kind.output
    bad_level = run("random", "--difficulty", "2")
    assert bad_level.exit_code == 2 and "0.0<=x<=1.0" in bad_level.output
