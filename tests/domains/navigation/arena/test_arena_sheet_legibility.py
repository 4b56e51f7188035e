"""The behaviour sheet a model reads: a complete legend at every size, readable labels, and the
start and target never hidden by a trajectory."""

import io

import numpy as np
import pytest
from arena_grids import make_grid

from currigen.domains.navigation.arena import load_builtin, parse_grid
from currigen.domains.navigation.arena._render import (
    SYMBOLS,
    TICK_PX,
    legend_labels,
    picture_key,
    render_arenas,
    sheet_figure,
)

EXPERT = load_builtin("expert")


def arenas(n: int):
    return [EXPERT[i % len(EXPERT)] for i in range(n)]


def straight_paths(chosen):
    """A path per arena from its start straight through its target and beyond."""
    out = []
    for a in chosen:
        start, target = np.asarray(a.start), np.asarray(a.target)
        out.append(np.linspace(start, target + 0.3 * (target - start), 50).clip(0.0, 1.0))
    return out


def cell_labels(ax):
    return [t for t in ax.texts if t.get_gid() == "cell-label"]


def panels(fig):
    return [ax for ax in fig.axes if ax.axison]


@pytest.mark.parametrize("max_side_px", [None, 1000])
@pytest.mark.parametrize("n", list(range(1, 13)))
def test_the_legend_names_every_symbol_and_lies_wholly_inside_the_sheet(n, max_side_px):
    chosen = arenas(n)
    fig = sheet_figure(chosen, trajectories=straight_paths(chosen), max_side_px=max_side_px)
    renderer, legend = fig.canvas.get_renderer(), fig.legends[0]
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels == legend_labels(with_trajectories=True)
    assert labels == ["start", "target", "wall", "trajectory", "end of trajectory"]
    width, height = fig.get_size_inches() * fig.dpi
    box = legend.get_window_extent(renderer)
    assert box.x0 >= 0 and box.y0 >= 0 and box.x1 <= width and box.y1 <= height
    for text in legend.get_texts():  # every label drawn in full, none clipped at the edge
        t = text.get_window_extent(renderer)
        assert t.x0 >= 0 and t.x1 <= width
    for ax in panels(fig):
        assert not box.overlaps(ax.get_window_extent(renderer))
        for label in cell_labels(ax):
            assert not box.overlaps(label.get_window_extent(renderer))
    if max_side_px is not None:
        assert max(width, height) <= max_side_px + 0.5


def test_a_sheet_without_trajectories_lists_only_the_arena_symbols():
    fig = sheet_figure(arenas(3))
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["start", "target", "wall"]


@pytest.mark.parametrize("n, max_side_px", [(1, None), (4, None), (8, None), (9, None), (8, 800)])
def test_tick_labels_are_at_least_nine_pixels_tall_at_the_size_drawn(n, max_side_px):
    fig = sheet_figure(arenas(n), max_side_px=max_side_px)
    renderer = fig.canvas.get_renderer()
    for ax in panels(fig):
        labels = cell_labels(ax)
        assert len(labels) >= 16
        for label in labels:
            assert label.get_fontsize() * fig.dpi / 72 >= 9.0
            # Drawn glyphs, not just the nominal size: digits are about 0.7 of the font size.
            assert label.get_window_extent(renderer).height >= 9.0
    assert TICK_PX >= 9.0


def test_tick_labels_do_not_overlap_each_other():
    fig = sheet_figure(arenas(8), max_side_px=800)
    renderer = fig.canvas.get_renderer()
    ax = panels(fig)[0]
    extents = [t.get_window_extent(renderer) for t in cell_labels(ax)]
    for i, a in enumerate(extents):
        for b in extents[i + 1 :]:
            assert not a.overlaps(b)


def test_a_limit_too_small_for_readable_panels_gives_a_larger_image_and_a_warning(caplog):
    fig = sheet_figure(arenas(8), max_side_px=300)
    assert "do not fit in 300 px" in caplog.text
    ax = panels(fig)[0]
    assert all(t.get_fontsize() * fig.dpi / 72 >= 9 for t in cell_labels(ax))


def test_the_png_names_its_legend_entries_in_its_description():
    from PIL import Image

    chosen = arenas(2)
    png = render_arenas(chosen, trajectories=straight_paths(chosen))
    legend = ", ".join(legend_labels(with_trajectories=True))
    assert Image.open(io.BytesIO(png)).info["Description"] == f"legend: {legend}"


def pixel_at(png: bytes, fig, ax, xy) -> np.ndarray:
    from matplotlib.image import imread

    image = imread(io.BytesIO(png), format="png")[..., :3]
    x, y = ax.transData.transform(xy)
    height = image.shape[0]
    return image[int(round(height - y)), int(round(x))]


def test_start_and_target_stay_visible_where_the_trajectory_runs_over_them():
    grid = make_grid([], start=(7, 2), target=(7, 12))
    arena = parse_grid(grid)
    # A path that starts on the start, loops over the target and ends right on it.
    path = np.linspace(np.asarray(arena.start), np.asarray(arena.target), 80)
    loop = np.asarray(arena.target) + 0.03 * np.c_[np.cos(np.linspace(0, 12, 60)),
                                                   np.sin(np.linspace(0, 12, 60))]  # fmt: skip
    path = np.vstack([path, loop, np.asarray(arena.target)[None]])
    fig = sheet_figure([arena], trajectories=[path])
    png = render_arenas([arena], trajectories=[path])
    ax = panels(fig)[0]
    target = pixel_at(png, fig, ax, arena.target)
    start = pixel_at(png, fig, ax, arena.start)
    red = np.array([0xD7, 0x19, 0x1C]) / 255
    green = np.array([0x1A, 0x96, 0x41]) / 255
    assert np.abs(target - red).max() < 0.08
    assert np.abs(start - green).max() < 0.08


def test_start_and_target_are_drawn_above_the_trajectory_and_its_end_marker():
    s = SYMBOLS
    assert min(s["start"].zorder, s["target"].zorder) > max(s["trajectory"].zorder, s["end"].zorder)


def test_the_picture_key_names_every_symbol_as_it_is_drawn():
    key = picture_key()
    for symbol in SYMBOLS.values():
        assert symbol.words in key
    assert "row" in key and "column" in key and "0 at the top" in key
    assert SYMBOLS["trajectory"].words not in picture_key(with_trajectories=False)
