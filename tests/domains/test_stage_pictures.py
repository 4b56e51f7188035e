"""Runs that draw only the pictures their teacher is sent, and the rest drawn later.

A campaign's runs use ``pictures="sent"``; whatever they skip must come out of
``draw_missing_pictures`` byte for byte as a run with ``pictures="all"`` draws it, and the
numbers of the two runs must be the same.
"""

from __future__ import annotations

import json
import shutil

import pytest

from currigen.curriculum import RunConfig, draw_missing_pictures, run_curriculum
from currigen.report import render_report

PICTURES = ("progression.png", "behaviour.png", "test.png")


def _run(root, pictures):
    config = RunConfig(teacher="expert", stages=3, evaluations=150, seed=4, pictures=pictures)
    return run_curriculum(config, root)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("pictures")
    return (root / "all", _run(root / "all", "all")), (root / "sent", _run(root / "sent", "sent"))


def _results(summary):
    """What a run found, without its timings and picture paths."""
    timings_and_paths = ("wall_time_s", "teacher_time_s", "images")
    stages = summary.model_dump(mode="json")["stages"]
    return [{k: v for k, v in s.items() if k not in timings_and_paths} for s in stages]


def test_a_run_that_draws_only_what_is_sent_finds_the_same_numbers(runs):
    (all_dir, all_summary), (sent_dir, sent_summary) = runs
    assert _results(sent_summary) == _results(all_summary)
    assert (sent_dir / "best.json").read_bytes() == (all_dir / "best.json").read_bytes()
    for k in (1, 2, 3):
        assert json.loads((sent_dir / f"stages/stage_{k:02d}/metrics.json").read_text()) == (
            json.loads((all_dir / f"stages/stage_{k:02d}/metrics.json").read_text())
        )


def test_the_expert_teacher_is_sent_no_picture_so_none_is_drawn_during_the_run(runs):
    (_, all_summary), (sent_dir, sent_summary) = runs
    assert all(
        s.images.model_dump() == dict.fromkeys(s.images.model_dump()) for s in sent_summary.stages
    )
    assert not any((sent_dir / "stages").rglob("*.png"))
    assert all(s.images.test and s.images.behaviour for s in all_summary.stages)


def test_pictures_drawn_later_are_the_bytes_the_run_would_have_drawn(tmp_path, runs):
    (all_dir, _), (sent_dir, _) = runs
    later = tmp_path / "later"
    _run(later, "sent")
    drawn = draw_missing_pictures(later, stages=[2])
    assert sorted(p.name for p in drawn[2].values()) == sorted(PICTURES)
    assert not any((later / "stages/stage_01").glob("*.png"))  # only the stage asked for
    drawn = draw_missing_pictures(later)
    for k in (1, 2, 3):
        for name in PICTURES:
            path = later / f"stages/stage_{k:02d}/{name}"
            assert path.read_bytes() == (all_dir / f"stages/stage_{k:02d}/{name}").read_bytes()
            assert drawn[k][name.removesuffix(".png")] == path
    stamps = {p: p.stat().st_mtime_ns for p in later.rglob("*.png")}
    draw_missing_pictures(later)  # nothing is missing any more: nothing is drawn again
    assert {p: p.stat().st_mtime_ns for p in later.rglob("*.png")} == stamps


def test_the_report_of_such_a_run_shows_every_picture(tmp_path, runs):
    (all_dir, _), _ = runs
    later = tmp_path / "for_report"
    _run(later, "sent")
    html = render_report(later)
    assert html.count("<img") == render_report(all_dir).count("<img")
    assert len(list(later.rglob("*.png"))) == 3 * len(PICTURES)


def test_a_run_continues_with_the_other_picture_setting(tmp_path):
    out = tmp_path / "run"
    first = _run(out, "all")
    again = _run(out, "sent")  # the same run: returned as it is, not refused
    assert _results(again) == _results(first)


def test_a_report_whose_pictures_cannot_be_drawn_says_why_and_shows_the_rest(tmp_path, runs):
    _, (sent_dir, _) = runs
    broken = tmp_path / "broken"
    shutil.copytree(sent_dir, broken)
    (broken / "stages/stage_01/archive.json").unlink()  # stage 1's state is gone
    html = render_report(broken)
    assert "Some stage pictures were not drawn" in html
    assert "archive.json" in html  # the reason names the missing file
