"""The progression plot says what its lines are and stays readable at every size sent."""

import io

import numpy as np
import pytest

from currigen.domains.navigation._plots import (
    PROGRESSION_KEY,
    progression_figure,
    progression_png,
)


def record(n_cases: int, iterations: int = 6):
    rng = np.random.default_rng(n_cases)
    evaluations = np.arange(1, iterations + 1) * 100
    return evaluations, rng.uniform(0.0, 0.8, size=(iterations, n_cases))


@pytest.mark.parametrize("n_cases", [1, 2, 4, 8, 9, 12])
def test_the_progression_legend_names_every_case_inside_the_image(n_cases):
    evaluations, distances = record(n_cases)
    names = [f"s{i}" for i in range(n_cases)]
    fig = progression_figure(evaluations, distances, names)
    renderer = fig.canvas.get_renderer()
    legend = fig.axes[0].get_legend()
    assert [t.get_text() for t in legend.get_texts()] == names
    width, height = fig.get_size_inches() * fig.dpi
    box = legend.get_window_extent(renderer)
    assert box.x0 >= 0 and box.y0 >= 0 and box.x1 <= width and box.y1 <= height


def test_each_line_is_the_recorded_final_distance_of_its_case():
    evaluations, distances = record(3)
    fig = progression_figure(evaluations, distances, ["s0", "s1", "s2"])
    for c, line in enumerate(fig.axes[0].get_lines()):
        np.testing.assert_array_equal(line.get_xdata(), evaluations)
        np.testing.assert_array_equal(line.get_ydata(), distances[:, c])


def test_more_than_ten_lines_differ_in_style_where_colours_repeat():
    evaluations, distances = record(12)
    lines = progression_figure(evaluations, distances, [f"s{i}" for i in range(12)]).axes[0].lines
    looks = {(line.get_color(), line.get_linestyle()) for line in lines}
    assert len(looks) == 12


def test_the_plot_and_the_prompt_words_both_say_the_policy_is_chosen_by_fitness():
    evaluations, distances = record(2)
    fig = progression_figure(evaluations, distances, ["s0", "s1"])
    texts = " ".join(t.get_text() for t in fig.findobj(match=lambda a: hasattr(a, "get_text")))
    assert "final distance" in texts.lower() and "fitness" in texts
    assert "final distance" in PROGRESSION_KEY and "by fitness" in PROGRESSION_KEY
    assert "go up" in PROGRESSION_KEY


def test_an_image_size_limit_shrinks_the_plot_but_not_its_text():
    from matplotlib.image import imread

    evaluations, distances = record(4)
    names = ["s0", "s1", "s2", "s3"]
    full = imread(io.BytesIO(progression_png(evaluations, distances, names)), format="png")
    small = progression_png(evaluations, distances, names, max_side_px=600)
    image = imread(io.BytesIO(small), format="png")
    assert max(image.shape[:2]) <= 600 < max(full.shape[:2])
    fig = progression_figure(evaluations, distances, names, max_side_px=600)
    ticks = fig.axes[0].get_xticklabels()
    assert all(t.get_fontsize() * fig.dpi / 72 >= 9 for t in ticks)
    with pytest.raises(ValueError, match="--image-size"):
        progression_png(evaluations, distances, names, max_side_px=200)
