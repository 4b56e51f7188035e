"""One error rule for every command: a few lines naming the problem, exit 2 for bad input, 1
for a failure at run time, never a traceback."""

from __future__ import annotations

import subprocess
import sys

import click
import pytest
from click.testing import CliRunner

from currigen.cli._errors import CommandError, capped, run_main
from currigen.cli.main import cli


def _invoke(*args):
    return CliRunner().invoke(cli, list(args))


def _assert_clear(result, code: int, *names: str) -> None:
    assert result.exit_code == code, result.output
    assert isinstance(result.exception, SystemExit), result.exception
    assert "Traceback" not in result.output
    assert result.output.startswith("Error:"), result.output
    assert len(result.output.splitlines()) <= 12, result.output
    for name in names:
        assert name in result.output


@pytest.mark.parametrize(
    "args, named",
    [
        (["--test-arenas", "BAD"], "BAD"),
        (["--teacher", "file:BAD"], "BAD"),
        (["--teacher", "procedural:nonsense"], "nonsense"),
    ],
)
def test_a_bad_run_flag_is_a_usage_error_of_a_few_lines_and_no_run_directory(
    tmp_path, monkeypatch, args, named
):
    monkeypatch.chdir(tmp_path)
    result = _invoke("run", "--out", "r", "--stages", "1", "--evals", "3", *args)
    _assert_clear(result, 2, named)
    assert not (tmp_path / "r").exists(), "a run that cannot start must leave no directory"


def test_a_bad_arena_file_for_the_test_set_is_listed_briefly_with_its_line(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("# comment\nname " + "q" * 100_000 + "\n")
    result = _invoke("run", "--out", str(tmp_path / "r"), "--test-arenas", str(bad))
    _assert_clear(result, 2, str(bad), "line 2")


def test_resume_on_a_corrupt_summary_names_the_file(tmp_path):
    run = tmp_path / "r"
    result = _invoke(
        "run", "--out", str(run), "--teacher", "expert", "--stages", "1", "--evals", "3",
        "--quiet", "--no-report",
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    text = (run / "summary.json").read_text()
    (run / "summary.json").write_text(text.replace('"complete"', '"running"')[:150])
    _assert_clear(_invoke("resume", str(run)), 2, str(run / "summary.json"))


def test_a_campaign_with_several_problems_lists_them_all_with_exit_code_2(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text(
        '[campaign]\nname = "x"\nseeds = [1, 1]\nrepetitions = 2\ntest_arenas = "nope.txt"\n'
        '[[methods]]\nname = "a"\nteacher = "nosuch"\n'
        '[[methods]]\nname = "b"\nteacher = "file:missing.txt"\n'
    )
    result = _invoke("campaign", str(path), "--out", str(tmp_path / "out"))
    _assert_clear(result, 2, "nosuch", "missing.txt", "nope.txt", "repeated")
    assert not (tmp_path / "out").exists()


def test_a_campaign_file_that_is_not_utf8_names_its_line(tmp_path):
    path = tmp_path / "c.toml"
    path.write_bytes(b'[campaign]\nname = "caf\xe9"\n')
    _assert_clear(_invoke("campaign", str(path), "--out", str(tmp_path / "o")), 2, "line 2")


def test_an_unexpected_error_is_one_line_and_exit_code_1(monkeypatch, capsys):
    @click.group()
    def group():
        pass

    @group.command()
    def boom():
        raise RuntimeError("something odd\n" * 20)

    monkeypatch.setattr("sys.argv", ["currigen", "boom"])
    monkeypatch.delenv("CURRIGEN_DEBUG", raising=False)
    with pytest.raises(SystemExit) as stop:
        run_main(group)
    err = capsys.readouterr().err
    assert stop.value.code == 1
    assert "Traceback" not in err and "internal error: RuntimeError" in err
    assert len(err.splitlines()) <= 4


def test_long_messages_are_capped_with_a_count_of_the_rest():
    text = capped("\n".join(f"line {i}" for i in range(100)), 5)
    assert text.splitlines()[-1] == "  ... and 96 more lines"
    assert CommandError("x", 2).exit_code == 2


@pytest.mark.parametrize("command", ["campaign", "report", "bench", "selftest"])
def test_a_commands_help_does_not_load_the_error_types_modules(command):
    # ``--help`` ends in click's Exit, which the error rule passes through untouched. Matching
    # it against the typed errors first imported SciPy, numba and pyribs: 2-3 s per help page.
    # These commands import nothing heavy at module level, so their help must stay light.
    probe = (
        "import sys\n"
        "from currigen.cli.main import main\n"
        f"sys.argv = ['currigen', {command!r}, '--help']\n"
        "try:\n"
        "    main()\n"
        "except SystemExit as stop:\n"
        "    assert stop.code == 0, stop.code\n"
        "heavy = [m for m in ('scipy.stats', 'numba', 'ribs', 'currigen.experiments')"
        " if m in sys.modules]\n"
        "print('HEAVY', heavy)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=60, check=True
    )
    assert "Usage:" in done.stdout
    assert "HEAVY []" in done.stdout, done.stdout[-300:]
