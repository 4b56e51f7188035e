"""docs/ is a record that cannot drift: its links resolve, its scripts run and pass ruff."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
RECORD = DOCS / "reproduction"
MARKDOWN = [ROOT / "README.md", *sorted(DOCS.rglob("*.md"))]
# [text](target) and ![alt](target); the target ends at the first space or closing bracket.
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
# A path into the docs folder, written in code or prose (a file or a folder).
DOCS_PATH = re.compile(r"(?<![\w/.])(docs/[\w./-]*[\w/])")


def _local_links(page: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)  # code blocks hold no links
    targets = (t.split("#", 1)[0] for t in LINK.findall(text))
    return [t for t in targets if t and "://" not in t and not t.startswith("mailto:")]


@pytest.mark.parametrize("page", MARKDOWN, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_of_a_page_points_to_a_file_that_exists(page):
    missing = [t for t in _local_links(page) if not (page.parent / t).exists()]
    assert not missing, f"{page.relative_to(ROOT)} links to missing files: {missing}"


def test_every_docs_path_named_in_the_package_or_the_tests_exists():
    missing = set()
    for source in [*(ROOT / "src").rglob("*.py"), *(ROOT / "tests").rglob("*.py")]:
        for path in DOCS_PATH.findall(source.read_text()):
            if not (ROOT / path).exists():
                missing.add(f"{source.relative_to(ROOT)}: {path}")
    assert not missing, sorted(missing)


def test_every_study_folder_of_the_record_has_a_readme():
    folders = [p for p in RECORD.iterdir() if p.is_dir()]
    assert folders
    assert not [p.name for p in folders if not (p / "README.md").exists()]


def test_the_record_index_lists_every_study_folder():
    index = (RECORD / "README.md").read_text()
    listed = {t.split("/", 1)[0] for t in _local_links(RECORD / "README.md")}
    unlisted = [p.name for p in RECORD.iterdir() if p.is_dir() and p.name not in listed]
    assert not unlisted, f"add these studies to docs/reproduction/README.md: {unlisted}"
    assert "| study |" in index


@pytest.mark.skipif(importlib.util.find_spec("ruff") is None, reason="needs ruff (dev extra)")
def test_every_python_file_under_docs_passes_ruff():
    result = subprocess.run(
        [sys.executable, "-m", "ruff", "check", "--no-cache", str(DOCS)],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def _table_rows(text: str) -> list[str]:
    return [line for line in text.splitlines() if line.startswith("| ")]


@pytest.mark.parametrize(
    ("budget", "label"),
    [("budget-10k", "8 x 10,000 (the paper's budget)"), ("budget-2k", "8 x 2,000")],
)
def test_the_teacher_tables_come_out_of_the_committed_results(budget, label):
    folder = RECORD / "teachers" / budget
    script = RECORD / "teachers" / "tables.py"
    result = subprocess.run(
        [sys.executable, str(script), str(folder), label, "--name", "v2"],
        capture_output=True,
        text=True,
        check=True,
    )
    committed = _table_rows((folder / "tables.md").read_text())
    made = _table_rows(result.stdout)
    assert len(made) == len(committed)
    for mine, theirs in zip(made, committed, strict=True):
        if mine.endswith("| – | – |"):  # node counts and teacher time need runs/, not committed
            theirs = theirs.rsplit("|", 3)[0] + "| – | – |"
        assert mine == theirs
