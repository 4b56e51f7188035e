"""Around the formulas: the input glossary and its page, the input ranges, the time limit."""

from __future__ import annotations

import signal
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.sim._single import kernel_episode
from currigen.gp import (
    INPUT_NAMES,
    INPUTS,
    TreeShape,
    glossary_lines,
    glossary_markdown,
    input_glossary,
    ramped_half_and_half,
)
from currigen.gp._intervals import input_box
from currigen.gp._timelimit import TimeLimitExceeded, call_with_time_limit

DOCS = Path(__file__).resolve().parents[2] / "docs" / "inputs.md"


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
    box = input_box("in-range")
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


def test_the_time_limit_stops_a_long_computation_on_the_main_thread():
    started = time.monotonic()
    with pytest.raises(TimeLimitExceeded):
        call_with_time_limit(0.2, lambda: time.sleep(5))
    assert time.monotonic() - started < 2


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_the_time_limit_holds_when_its_first_interrupt_lands_in_a_finalizer():
    # CPython prints and drops an exception raised inside __del__ (or a weakref or gc
    # callback). An alarm that fires there must not be the last word: the computation that
    # goes on afterwards is still stopped.
    class SlowToDie:
        def __del__(self):
            until = time.monotonic() + 0.3
            while time.monotonic() < until:
                pass

    def work() -> str:
        SlowToDie()  # dropped at once: its __del__ runs through the limit
        until = time.monotonic() + 3.0
        while time.monotonic() < until:
            sum(range(100))
        return "ran to the end"

    reported = []
    outer_hook = sys.unraisablehook
    sys.unraisablehook = reported.append
    try:
        started = time.monotonic()
        with pytest.raises(TimeLimitExceeded):
            call_with_time_limit(0.1, work)
        assert time.monotonic() - started < 2
        # Nothing is left armed: a later pause is not interrupted.
        time.sleep(0.2)
        # The dropped interrupt was expected, so it is not reported as an ignored exception;
        # and the hook in place before is back.
        assert sys.unraisablehook == reported.append
    finally:
        sys.unraisablehook = outer_hook
    assert [r.exc_type for r in reported] == []


def test_the_time_limit_stops_a_long_computation_on_another_thread():
    def busy() -> None:
        while True:
            sum(range(100))

    outcome: list[str] = []

    def worker() -> None:
        try:
            call_with_time_limit(0.2, busy)
        except TimeLimitExceeded:
            outcome.append("stopped")

    thread = threading.Thread(target=worker, daemon=True)
    thread.start()
    thread.join(timeout=10)
    assert outcome == ["stopped"]


def test_the_time_limit_returns_the_value_and_keeps_an_outer_alarm():
    previous = signal.signal(signal.SIGALRM, lambda *a: None)
    signal.setitimer(signal.ITIMER_REAL, 100.0)
    try:
        assert call_with_time_limit(5, lambda: 42) == 42
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 90 < left <= 100
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
