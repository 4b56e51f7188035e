"""docs/extending.md shows the example package as it is, and its commands work."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

from click.testing import CliRunner

from currigen.cli.main import cli

GUIDE = Path(__file__).parents[2] / "docs" / "extending.md"
PACKAGE = Path(__file__).parent / "currigen_example"
BLOCK = re.compile(r'```\w+ title="([^"]+)"\n(.*?)```\n', re.S)


def test_every_file_of_the_example_package_is_shown_in_the_guide_exactly():
    shown = dict(BLOCK.findall(GUIDE.read_text()))
    files = {
        p.relative_to(PACKAGE).as_posix()
        for p in PACKAGE.rglob("*")
        if p.is_file() and p.suffix in (".py", ".toml")
    }
    assert set(shown) == files
    for rel, text in shown.items():
        assert text == (PACKAGE / rel).read_text(), f"docs/extending.md differs from {rel}"


def test_the_commands_of_the_guide_run(example_plugin, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    bash = GUIDE.read_text().split("```bash\n", 1)[1].split("```", 1)[0]
    commands = [shlex.split(line)[1:] for line in bash.splitlines() if line.startswith("currigen ")]
    assert len(commands) == 2
    for args in commands:
        result = CliRunner().invoke(cli, args)
        assert result.exit_code == 0, result.output
        out = Path(args[args.index("--out") + 1])
        summary = json.loads((out / "summary.json").read_text())
        assert summary["status"] == "complete" and summary["config"]["domain"] == "function"
        assert "max_gap" in summary["stages"][-1]["metrics"]["test"][0]["extras"]
