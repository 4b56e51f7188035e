"""Results and run directories of format 1 stay readable and analysable."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pandas as pd
import pytest

from currigen.experiments import campaign_statistics, tidy_results
from currigen.experiments._tidy import read_results

ROOT = Path(__file__).parents[2]
REPRODUCTION = ROOT / "docs" / "reproduction" / "paper-s1"
V1 = ROOT / "tests" / "data" / "run_format_v1"


def _markdown_rows(path: Path) -> list[list[str]]:
    lines = [ln for ln in path.read_text().splitlines() if ln.startswith("| ")]
    return [[cell.strip() for cell in ln.strip("|").split("|")] for ln in lines[1:]]


def test_the_reproduction_results_of_format_1_read_into_the_current_columns():
    old = pd.read_csv(REPRODUCTION / "results.csv")
    assert not any(c.endswith("_quality") for c in old.columns)  # really format 1
    results = read_results(REPRODUCTION / "results.csv")
    names = [
        c.removeprefix("test_").removesuffix("_reached") for c in old if c.endswith("_reached")
    ]
    assert names
    for name in names:
        assert (
            results[f"test_{name}_quality"].tolist() == old[f"test_{name}_final_distance"].tolist()
        )
        assert results[f"test_{name}_solved"].tolist() == old[f"test_{name}_reached"].tolist()
        assert str(results[f"test_{name}_solved"].dtype) == "boolean"


def test_the_reproduction_statistics_come_out_the_same_from_the_old_table():
    results = read_results(REPRODUCTION / "results.csv")
    order = list(dict.fromkeys(results["method"]))
    summary = campaign_statistics(results, order).summary
    published = _markdown_rows(REPRODUCTION / "summary.md")
    assert len(published) == len(summary)
    for row, (_, mine) in zip(published, summary.iterrows(), strict=True):
        variant, method, metric, n, median, q1, q3 = row
        assert (mine["variant"], mine["method"], mine["metric"]) == (variant, method, metric)
        assert int(mine["n"]) == int(n)
        for value, text in ((mine["median"], median), (mine["q1"], q1), (mine["q3"], q3)):
            assert f"{value:.3f}" == text


def test_run_directories_of_format_1_make_the_same_rows_as_their_records(tmp_path):
    runs = tmp_path / "runs" / "m"
    shutil.copytree(V1 / "run_v1_batch", runs / "rep_01_batch")
    shutil.copytree(V1 / "run_v1", runs / "rep_01")
    results = tidy_results(tmp_path)
    assert set(results.variant) == {"progressive", "batch"}
    assert results.loc[results.variant == "progressive", "stage"].tolist() == [1, 2]
    quality = [c for c in results.columns if re.fullmatch(r"test_.+_quality", c)]
    assert len(quality) == 8  # the built-in test arenas
    for col in quality:
        extra = col.replace("_quality", "_final_distance")
        assert results[col].tolist() == pytest.approx(results[extra].tolist(), abs=0)
