"""The exit-code rule over every command: 0 done, 1 failed while working, 2 bad input or
usage, 130 interrupted; never a traceback, and at most 50 lines for one bad input.

Each case is one bad input to one command, and the code the rule gives it. A command added to
``currigen.cli.main`` without a case here fails ``test_every_command_has_a_bad_input_case``.
"""

from __future__ import annotations

import json
from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from currigen.cli._errors import run_main
from currigen.cli.main import cli

MAX_OUTPUT_LINES = 50
HUGE = "9" * 30  # more than 2^63 - 1, as an evaluation budget or a seed


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    """A complete two-stage run (expert teacher, a few evaluations)."""
    run = tmp_path_factory.mktemp("finished") / "run"
    args = ["run", "--out", str(run), "--teacher", "expert", "--stages", "2", "--evals", "3"]
    result = CliRunner().invoke(cli, [*args, "--quiet", "--no-report"])
    assert result.exit_code == 0, result.output
    return run


def _unfinished_copy(finished: Path, where: Path) -> Path:
    """``finished`` with its last stage forgotten, so that ``resume`` has work left."""
    import shutil

    run = where / "unfinished"
    shutil.copytree(finished, run)
    summary = json.loads((run / "summary.json").read_text())
    summary["status"], summary["stages"] = "running", summary["stages"][:1]
    (run / "summary.json").write_text(json.dumps(summary))
    return run


def _files(tmp: Path, finished: Path) -> dict[str, str]:
    """The bad inputs the cases below name: {placeholder: path}."""
    bad_arenas = tmp / "bad_arenas.txt"
    bad_arenas.write_text("".join(f"a{i} {'z' * 50}\n" for i in range(217)))
    empty = tmp / "empty.txt"
    empty.write_text("# only a comment\n")
    not_json = tmp / "policy.json"
    not_json.write_text("{not json")
    bad_toml = tmp / "bad.toml"
    bad_toml.write_text("[campaign\nname = 1\n")
    full = tmp / "full"
    full.mkdir()
    (full / "x").write_text("x")
    damaged = _unfinished_copy(finished, tmp)
    raw = (damaged / "transcript.jsonl").read_bytes()
    (damaged / "transcript.jsonl").write_bytes(raw[:20] + b"\xff" + raw[21:])
    newer = tmp / "newer"
    import shutil

    shutil.copytree(_unfinished_copy(finished, tmp / "n"), newer)
    summary = json.loads((newer / "summary.json").read_text())
    (newer / "summary.json").write_text(json.dumps({**summary, "format": "currigen-run/99"}))
    names = {"BAD_ARENAS": bad_arenas, "EMPTY": empty, "MISSING": tmp / "missing.txt"}
    names |= {"NOT_JSON": not_json, "BAD_TOML": bad_toml, "FULL": full, "TMP": tmp}
    names |= {"FINISHED": finished, "DAMAGED": damaged, "NEWER": newer, "OUT": tmp / "out.png"}
    return {key: str(path) for key, path in names.items()}


# (command line, exit code). Placeholders in capitals are replaced by _files().
CASES: list[tuple[str, int]] = [
    ("train --arenas MISSING --out TMP/t", 2),
    ("train --arenas EMPTY --out TMP/t", 2),
    (f"train --arenas builtin:expert --evals {HUGE} --out TMP/t", 2),
    (f"train --arenas builtin:expert --seed {HUGE} --out TMP/t", 2),
    ("train --arenas builtin:expert --init-from TMP --out TMP/t", 2),
    ("evaluate MISSING --arenas builtin:expert", 2),
    ("evaluate NOT_JSON --arenas builtin:expert", 2),
    ("evaluate FINISHED --arenas BAD_ARENAS", 2),
    ("arena check MISSING", 2),
    ("arena check EMPTY", 2),
    ("arena check BAD_ARENAS", 2),
    ("arena check builtin:nope", 2),
    ("arena show MISSING --out OUT", 2),
    ("arena show EMPTY --out OUT", 2),
    ("arena show BAD_ARENAS --out OUT", 2),
    ("arena repair " + "e" * 15 + "|" + "x|" * 40_000, 0),  # repaired: done, but capped
    ("arena repair ee --name " + "n" * 100_000, 2),
    (f"arena random --seed {HUGE}", 2),
    ("arena random --prefix " + "p" * 1_000, 2),
    ("arena export TMP --out TMP/a.txt", 2),
    ("arena nosuch", 2),
    ("policy show MISSING", 2),
    ("policy show NOT_JSON", 2),
    ("policy show FINISHED --latex --python", 2),
    ("policy stats TMP/nothing-here", 2),
    (f"bench --seed {HUGE}", 2),
    (f"bench --evals {HUGE}", 2),
    ("bench --seeds x,y --full-run", 2),
    ("bench --run-teacher file:MISSING", 2),
    ("run --out TMP/r --teacher nosuch", 2),
    ("run --out TMP/r --teacher run:FINISHED", 2),
    ("run --out TMP/r --teacher file:MISSING", 2),
    ("run --out TMP/r --test-arenas BAD_ARENAS", 2),
    (f"run --out TMP/r --stages 1 --evals {HUGE}", 2),
    (f"run --out TMP/r --seed {HUGE}", 2),
    ("run --out TMP/r --stages 101", 2),
    ("run --teacher llm --out TMP/r", 2),  # no API key in the environment
    ("run --teacher llm --thinking-budget 8000 --dry-run", 2),
    ("run --out FULL", 2),
    ("run --stages 1", 2),  # no --out
    ("run --out TMP/r --profile nosuch", 2),
    ("train --arenas builtin:expert --profile nosuch --out TMP/t", 2),
    ("evaluate FINISHED --arenas builtin:expert --profile nosuch", 2),
    ("resume TMP/missing", 2),
    ("resume TMP", 2),
    ("resume DAMAGED", 2),
    ("resume NEWER", 2),
    ("resume FINISHED --quiet --no-report", 0),
    ("campaign MISSING --dry-run", 2),
    ("campaign BAD_TOML --dry-run", 2),
    ("campaign campaigns/smoke.toml --dry-run --methods nosuch", 2),
    ("campaign campaigns/smoke.toml", 2),  # no --out
    ("campaign campaigns/smoke.toml --plan TMP", 2),  # not a finished campaign
    ("report TMP", 2),
    ("report FINISHED --runs", 2),  # --runs is for a campaign
    ("report TMP/missing", 2),
    ("prompt show nosuch", 2),
    ("prompt copy paper FULL", 2),
    ("selftest --tests TMP", 2),
    ("nosuch", 2),
]

ROOT = Path(__file__).parents[2]


def _argv(line: str, files: dict[str, str]) -> list[str]:
    out = []
    for word in line.split(" "):
        for key in sorted(files, key=len, reverse=True):
            word = word.replace(key, files[key])
        out.append(word)
    return out


@pytest.mark.parametrize(("line", "code"), CASES, ids=[c[0][:60] for c in CASES])
def test_one_bad_input_gets_the_rules_exit_code_a_short_message_and_no_traceback(
    line, code, finished, tmp_path, monkeypatch
):
    monkeypatch.chdir(ROOT)  # campaigns/smoke.toml
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    monkeypatch.delenv("CURRIGEN_DEBUG", raising=False)
    argv = _argv(line, _files(tmp_path, finished))
    result = CliRunner().invoke(cli, argv)
    output = result.output
    assert result.exit_code == code, output[-2000:]
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(
        result.exception
    )
    assert "Traceback" not in output
    assert len(output.splitlines()) <= MAX_OUTPUT_LINES, output[:3000]
    assert max((len(x) for x in output.splitlines()), default=0) <= 2_000, "a flooded line"


def test_every_command_has_a_bad_input_case():
    covered = {line.split(" ")[0] for line, _ in CASES}
    commands = set(cli.list_commands(click.Context(cli)))  # the core's and the plug-in's
    assert commands <= covered, commands - covered


@pytest.mark.parametrize(
    ("raised", "code"),
    [
        (KeyboardInterrupt(), 130),
        (click.exceptions.Abort(), 130),
        (OSError(28, "No space left on device"), 1),
        (FileNotFoundError(2, "No such file", "x.txt"), 2),
    ],
)
def test_the_process_maps_interrupts_and_os_errors_by_the_rule(raised, code, monkeypatch, capsys):
    @click.group()
    def group():
        pass

    @group.command()
    def work():
        raise raised

    monkeypatch.setattr("sys.argv", ["currigen", "work"])
    with pytest.raises(SystemExit) as stop:
        run_main(group)
    assert stop.value.code == code
    assert "Traceback" not in capsys.readouterr().err
