"""Navigation's 21 inputs: the glossary, its page, and the bounds the formulas assume."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from currigen.domains.navigation._inputs import (
    INPUT_NAMES,
    INPUTS,
    NAVIGATION_INPUTS,
    glossary_lines,
    glossary_markdown,
    input_glossary,
)
from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.sim._single import kernel_episode
from currigen.gp import N_INPUTS, TreeShape, ramped_half_and_half
from currigen.gp._intervals import input_box

DOCS = Path(__file__).resolve().parents[3] / "docs" / "inputs.md"


def test_the_glossary_explains_all_21_inputs_in_input_order():
    assert tuple(info.name for info in INPUTS) == INPUT_NAMES
    assert [info.index for info in INPUTS] == list(range(21))
    assert len({info.latex for info in INPUTS}) == 21
    by_name = {info.name: info for info in INPUTS}
    assert by_name["m_ray_p90"].kind == "mean" and "ray_p90" in by_name["m_ray_p90"].meaning
    assert by_name["d_target_angle"].kind == "trend" and by_name["d_target_angle"].high == 2
    assert "+90° (left)" in by_name["ray_p90"].meaning


def test_glossary_lines_cover_only_the_inputs_asked_for():
    lines = glossary_lines(["m_ray_p90", "ray_0"])
    assert [line.split()[0] for line in lines] == ["ray_0", "m_ray_p90"]
    with pytest.raises(ValueError, match="unknown input names.*ray_0"):
        input_glossary(["ray_zero"])


def test_docs_inputs_page_holds_the_glossary_table_verbatim():
    assert glossary_markdown() in DOCS.read_text(encoding="utf-8")


def test_real_episodes_never_feed_an_input_outside_its_in_range_bounds():
    # The in-range formulas drop branches on the strength of these bounds.
    box = input_box("in-range", NAVIGATION_INPUTS)
    rng = np.random.default_rng(5)
    trees = ramped_half_and_half(rng, 6, TreeShape(min_height=3, max_height=6))
    seen = []
    for arena, tree in zip(load_builtin("expert"), trees, strict=False):
        episode = kernel_episode(tree.ops, tree.vals, arena.segments, arena.start, arena.target,
                                 steps=300, record_inputs=True)  # fmt: skip
        seen.append(episode.inputs)
    inputs = np.concatenate(seen)
    for i, bound in enumerate(box):
        assert bound.lo <= inputs[:, i].min() and inputs[:, i].max() <= bound.hi, INPUT_NAMES[i]


def test_the_input_space_hands_gp_the_glossary_names_symbols_and_ranges():
    assert NAVIGATION_INPUTS.names == INPUT_NAMES and NAVIGATION_INPUTS.n == N_INPUTS
    assert NAVIGATION_INPUTS.latex == tuple(info.latex for info in INPUTS)
    assert NAVIGATION_INPUTS.low[0] == -1.0 and NAVIGATION_INPUTS.high[7] == 2.0
    # the wrapped angle may round an ulp past its range, so its bounds are a little wider
    assert NAVIGATION_INPUTS.high[6] > 1.0 and NAVIGATION_INPUTS.low[6] < -1.0
