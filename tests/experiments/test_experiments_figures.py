import json

import pytest
from PIL import Image

from currigen.experiments import METRICS
from currigen.experiments.figures import (
    archive_heatmap,
    arena_sheet,
    method_colors,
    png_bytes,
    run_progression_figure,
)


def test_campaign_figures_exist_as_png_and_pdf(analysed_campaign):
    figures = analysed_campaign / "figures"
    stems = [f"progression_{m}" for m in METRICS] + [f"final_{m}" for m in METRICS]
    for stem in [*stems, "batch_vs_progressive"]:
        assert (figures / f"{stem}.pdf").stat().st_size > 1000
        with Image.open(figures / f"{stem}.png") as image:
            assert image.size[0] > 300 and image.size[1] > 200


def test_statistics_files_exist_in_three_formats(analysed_campaign):
    stats = analysed_campaign / "stats"
    for stem in [
        "summary",
        "batch_vs_progressive",
        *[f"matrix_{m}" for m in METRICS],
        *[f"pairwise_{m}" for m in METRICS],
    ]:
        for ext in ("csv", "md", "tex"):
            assert (stats / f"{stem}.{ext}").exists(), f"{stem}.{ext}"
    assert "\\begin{tabular}" in (stats / "matrix_f_test.tex").read_text()
    assert "| method |" in (stats / "matrix_f_test.md").read_text()


def test_method_colours_are_fixed_by_campaign_order():
    a = method_colors(["n", "np", "expert"])
    assert a == {**method_colors(["n", "np"]), "expert": a["expert"]}
    assert len(set(a.values())) == 3


def test_ten_methods_get_ten_colours_and_the_first_eight_keep_theirs():
    names = [f"m{i}" for i in range(10)]
    ten = method_colors(names)
    assert len(set(ten.values())) == 10
    assert [ten[n] for n in names[:8]] == list(method_colors(names[:8]).values())


@pytest.fixture
def run_dir(analysed_campaign):
    return analysed_campaign / "runs" / "expert" / "rep_01"


def test_per_run_views_render(run_dir):
    for fig in (
        run_progression_figure(run_dir),
        arena_sheet(run_dir),
        archive_heatmap(run_dir / "stages/stage_03/archive.json"),
    ):
        assert png_bytes(fig).startswith(b"\x89PNG")


V1 = {"format": "currigen-archive/1", "bins": 10, "descriptor_range": [-0.5, 0.5]}
V2 = {"format": "currigen-archive/2", "bins": [10, 10], "descriptor_ranges": [[-0.5, 0.5]] * 2}


@pytest.mark.parametrize("grid", [V1, V2], ids=["format 1", "format 2"])
def test_archive_heatmap_reads_the_archive_snapshot_format(tmp_path, grid):
    snapshot = {
        **grid,
        "case_names": ["s0"],
        "elites": [
            {"descriptors": [0.45, -0.45], "fitness": 0.2},
            {"descriptors": [0.46, -0.41], "fitness": 0.1},  # same cell: keep 0.1
            {"descriptors": [9.0, 9.0], "fitness": 0.3},
        ],
    }  # clipped into the edge bin
    path = tmp_path / "archive.json"
    path.write_text(json.dumps(snapshot))
    fig = archive_heatmap(path)
    mesh = fig.axes[0].collections[0]
    values = mesh.get_array().reshape(10, 10)
    assert values[0, 9] == pytest.approx(0.1) and values[9, 9] == pytest.approx(0.3)
    assert values.mask.sum() == 98
    png_bytes(fig)


def test_archive_without_elites_is_a_clear_error(tmp_path):
    (tmp_path / "archive.json").write_text("{}")
    with pytest.raises(ValueError, match="no 'elites' list"):
        archive_heatmap(tmp_path / "archive.json")


def _ticks(width_in: float, names: list[str]):
    import matplotlib.pyplot as plt

    from currigen.experiments._figures import _set_method_ticks

    fig, ax = plt.subplots(figsize=(width_in, 3))
    try:
        _set_method_ticks(ax, range(len(names)), names)
        return [(t.get_text(), t.get_rotation()) for t in ax.get_xticklabels()]
    finally:
        plt.close(fig)


def test_method_labels_that_would_collide_are_broken_then_slanted():
    names = ["Expert", "Random", "Procedural v1", "Procedural v2"]
    # Wide: one line each, upright.
    assert _ticks(12, names) == [(n, 0.0) for n in names]
    # Four boxes in 4.3 inches (the final-stage figure): two lines, upright.
    assert _ticks(4.3, names)[2:] == [("Procedural\nv1", 0.0), ("Procedural\nv2", 0.0)]
    # Narrower still: one line each, slanted.
    assert {r for _, r in _ticks(2.2, names)} == {30.0}
    assert _ticks(2.2, names)[2][0] == "Procedural v1"
