"""Every ``design §N`` that the code and the tests cite is a section of docs/design.md."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DESIGN = ROOT / "docs" / "design.md"
# "design §4", "design §3, §5b", "design §4 and §5b", "``docs/design.md`` §3/§5b"
CITATION = re.compile(r"design(?:\.md)?`*\s*((?:§\d+[a-z]?(?:\s*(?:,|/|and)\s*)?)+)")
# "design §5b, "Cost"": the item named in quotes must be in that section.
NAMED = re.compile(r'design(?:\.md)?`*\s*§(\d+[a-z]?), "([^"]+)"')


def _sections() -> dict[str, str]:
    """``number -> text`` of every ``## §N ...`` section of docs/design.md."""
    parts = re.split(r"^## §(\d+[a-z]?)\b.*$", DESIGN.read_text(), flags=re.M)
    return dict(zip(parts[1::2], parts[2::2], strict=True))


def _sources() -> list[Path]:
    return sorted([*(ROOT / "src").rglob("*.py"), *(ROOT / "tests").rglob("*.py")])


def _citations() -> dict[str, set[str]]:
    """``section number -> {file, ...}`` of every design citation in src/ and tests/."""
    cited: dict[str, set[str]] = {}
    for source in _sources():
        for run in CITATION.findall(source.read_text()):
            for number in re.findall(r"§(\d+[a-z]?)", run):
                cited.setdefault(number, set()).add(str(source.relative_to(ROOT)))
    return cited


def test_the_design_keeps_the_section_numbers_of_the_reference():
    assert list(_sections()) == ["1", "2", "3", "4", "5", "5b", "6", "7", "8"]


def test_the_code_cites_the_design():
    assert len(_citations()) >= 5


def test_every_cited_section_of_the_design_exists():
    sections = _sections()
    missing = {n: sorted(files) for n, files in _citations().items() if n not in sections}
    assert not missing, f"cited but not in docs/design.md: {missing}"


def test_every_item_cited_by_name_is_in_its_section():
    sections = _sections()
    missing = []
    for source in _sources():
        for number, name in NAMED.findall(source.read_text()):
            if f"**{name}**" not in sections.get(number, ""):
                missing.append(f"{source.relative_to(ROOT)}: §{number} {name!r}")
    assert not missing, missing


def test_nothing_cites_a_spec_that_the_repository_does_not_hold():
    old = "SPEC" + " §"  # spelled apart so that this file does not match itself
    stale = [str(s.relative_to(ROOT)) for s in _sources() if old in s.read_text()]
    assert not stale, f"cite docs/design.md as 'design §N' instead: {stale}"
