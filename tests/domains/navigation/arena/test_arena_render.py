"""PNG rendering: bytes, determinism, trajectories, and row 0 drawn on top."""

import io

import numpy as np
import pytest
from arena_grids import make_grid

from currigen.domains.navigation.arena import load_builtin, parse_grid, render_arenas

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def decode(png: bytes) -> np.ndarray:
    from matplotlib.image import imread

    return imread(io.BytesIO(png), format="png")


def test_render_returns_png_bytes_and_writes_the_same_bytes_to_path(tmp_path):
    path = tmp_path / "arenas.png"
    data = render_arenas(load_builtin("expert")[:3], path, dpi=40)
    assert data.startswith(PNG_MAGIC)
    assert path.read_bytes() == data


def test_render_is_byte_for_byte_deterministic():
    arenas = load_builtin("classic")[:2]
    assert render_arenas(arenas, dpi=40) == render_arenas(arenas, dpi=40)


def test_ncols_sets_the_panel_grid_shape():
    arenas = load_builtin("test")[:4]
    wide = decode(render_arenas(arenas, ncols=4, dpi=30))
    tall = decode(render_arenas(arenas, ncols=1, dpi=30))
    assert wide.shape[1] > wide.shape[0] and tall.shape[0] > tall.shape[1]


def test_trajectories_may_be_none_an_array_with_heading_or_a_list_per_arena():
    arenas = load_builtin("expert")[:3]
    line = np.column_stack([np.linspace(0.2, 0.8, 50), np.linspace(0.2, 0.5, 50)])
    poses = np.column_stack([line, np.zeros(50)])  # (T, 3) poses: heading ignored
    plain = render_arenas(arenas, dpi=40)
    drawn = render_arenas(arenas, trajectories=[None, poses, [line, line[::-1]]], dpi=40)
    assert drawn != plain


def test_titles_replace_the_arena_names():
    arenas = load_builtin("expert")[:2]
    assert render_arenas(arenas, titles=["a", "b"], dpi=40) != render_arenas(arenas, dpi=40)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"titles": ["only one"]}, "titles has 1 entries"),
        ({"trajectories": [None]}, "trajectories has 1 entries"),
        ({"trajectories": [np.zeros(5), None]}, r"\(T, 2\) array"),
    ],
)
def test_render_rejects_per_arena_arguments_of_the_wrong_shape(kwargs, match):
    with pytest.raises(ValueError, match=match):
        render_arenas(load_builtin("expert")[:2], **kwargs)


def test_render_rejects_an_empty_list():
    with pytest.raises(ValueError, match="at least one arena"):
        render_arenas([])


def test_row_zero_of_the_grid_is_drawn_at_the_top_of_the_image():
    def dark_rows(wall_row: int) -> np.ndarray:
        grid = make_grid([(wall_row, c) for c in range(2, 13)], start=(7, 0), target=(7, 14))
        image = decode(render_arenas([parse_grid(grid)], dpi=60))
        return image[..., :3].mean(axis=2) < 0.3

    top, bottom = dark_rows(1), dark_rows(13)
    only_top = np.argwhere(top & ~bottom)[:, 0].mean()
    only_bottom = np.argwhere(bottom & ~top)[:, 0].mean()
    assert only_top < only_bottom  # image rows count downward
