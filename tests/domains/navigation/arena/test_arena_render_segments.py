"""Drawing arenas of segments, and drawing any arena in the jgea frame."""

import io

import numpy as np
import pytest

from currigen.domains.navigation.arena import load_builtin, parse_segments, render_arenas
from currigen.domains.navigation.arena._render import legend_labels, sheet_figure


def _labels(ax) -> list[str]:
    return [t.get_text() for t in ax.texts if t.get_gid() == "cell-label"]


def _decode(png: bytes) -> np.ndarray:
    from matplotlib.image import imread

    return imread(io.BytesIO(png), format="png")


def test_an_arena_of_segments_is_labelled_in_metres_as_its_text_reads():
    fig = sheet_figure([parse_segments("extent 1 1; start 0.2 0.8; target 0.8 0.2")])
    labels = _labels(fig.axes[0])
    assert labels[:2] == ["0", "0"] and "0.2" in labels and labels[-1] == "1"
    # y is measured down from the top, as in the text: the label "0" sits at the top edge.
    y_zero = [t.xy[1] for t in fig.axes[0].texts if t.get_text() == "0" and t.xy[0] == 0.0]
    assert y_zero[-1] == 1.0  # paper frame: the top is y = 1


def test_the_slanted_walls_of_the_authors_arenas_are_drawn():
    fig = sheet_figure(load_builtin("jgea-test"))
    (walls,) = [c for c in fig.axes[4].collections if c.get_zorder() == 2]
    drawn = [tuple(np.round(p.vertices.ravel(), 9)) for p in walls.get_paths()]
    arena = load_builtin("jgea-test")[4]  # yMazeN2S
    assert len(drawn) == len(arena.segments)
    assert any(x1 != x2 and y1 != y2 for x1, y1, x2, y2 in drawn)


def test_ranges_get_light_boxes_and_legend_entries_only_when_a_sheet_has_them():
    with_ranges = sheet_figure(load_builtin("jgea-test"))
    texts = [t.get_text() for t in with_ranges.legends[0].get_texts()]
    assert texts == legend_labels(with_trajectories=False, with_ranges=True)
    assert "start range" in texts and "target range" in texts
    without = sheet_figure(load_builtin("jgea-test")[:1])
    assert "start range" not in [t.get_text() for t in without.legends[0].get_texts()]


def test_in_the_jgea_frame_the_axes_are_turned_over_so_the_picture_keeps_row_0_on_top():
    grid = load_builtin("expert")[2]
    paper = sheet_figure([grid]).axes[0]
    jgea = sheet_figure([grid], coordinates="jgea", cell_size=0.1).axes[0]
    assert paper.get_ylim()[0] < paper.get_ylim()[1]
    assert jgea.get_ylim()[0] > jgea.get_ylim()[1]
    assert jgea.get_xlim()[1] == pytest.approx(1.5 + 0.015)
    assert _labels(paper) == _labels(jgea)


def test_a_trajectory_in_the_jgea_frame_lands_where_the_same_path_lands_in_the_paper_frame():
    arena = load_builtin("jgea-test")[1]
    down = arena.jgea_geometry()
    path_down = np.array([down.start, down.target])
    path_up = np.array([arena.start, arena.target])
    a = _decode(render_arenas([arena], trajectories=[path_up], dpi=40))
    b = _decode(render_arenas([arena], trajectories=[path_down], coordinates="jgea", dpi=40))
    assert a.shape == b.shape and np.abs(a - b).mean() < 0.01


def test_an_unknown_frame_is_refused():
    with pytest.raises(ValueError, match="coordinates must be one of paper, jgea"):
        render_arenas(load_builtin("expert")[:1], coordinates="screen")
