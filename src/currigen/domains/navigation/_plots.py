"""The feedback pictures: the progression plot and the behaviour sheet (PNG bytes).

matplotlib is imported inside the functions, so importing the plug-in stays light.

The progression plot keeps the paper's quantity, the final distance to the target of the
best-so-far policy on each case. That policy is the one with the best *fitness* over the whole
bag, so one case's line can rise when a policy better overall takes over; the plot's subtitle and
:data:`PROGRESSION_KEY` (the words the prompts use for it) both say so.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from currigen.domains.navigation.arena import Arena, render_arenas

if TYPE_CHECKING:  # the prompt texts import this module; keep it free of the simulator
    from currigen.domains.navigation.sim import EpisodeBatch

#: What the lines of :func:`progression_png` are, in the words the prompts use.
PROGRESSION_KEY = (
    "It has one line per arena, named s0, s1, ... in its legend. Each line is the final "
    "distance to the target, on that arena, of the policy that is best so far by fitness, the "
    "score the optimizer minimizes over all arenas together; so one arena's line can go up when "
    "a policy that is better overall takes over."
)

_WIDTH_IN, _HEIGHT_IN = 7.2, 4.0
_MIN_WIDTH_IN = 4.8  # below this the axis labels and the legend no longer fit


def progression_png(
    evaluations: np.ndarray,
    final_distance: np.ndarray,
    case_names: Sequence[str],
    *,
    max_side_px: int | None = None,
    dpi: int = 100,
) -> bytes:
    """Final distance of the best-by-fitness policy against evaluations, one line per case.

    Args:
        evaluations: ``(I,)`` evaluations after each iteration.
        final_distance: ``(I, C)`` final distance of s* on each case, metres.
        case_names: ``C`` legend labels (``s0, s1, ...``).
        max_side_px: Longest side of the image in pixels (the text keeps its size).
        dpi: Resolution.

    Raises:
        ValueError: ``max_side_px`` is too small for a readable plot.
    """
    fig = progression_figure(
        evaluations, final_distance, case_names, max_side_px=max_side_px, dpi=dpi
    )
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
    return buffer.getvalue()


def progression_figure(
    evaluations: np.ndarray,
    final_distance: np.ndarray,
    case_names: Sequence[str],
    *,
    max_side_px: int | None = None,
    dpi: int = 100,
):
    """The matplotlib ``Figure`` that :func:`progression_png` saves."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    width = _WIDTH_IN
    if max_side_px is not None:
        width = min(width, max_side_px / dpi)
        if width < _MIN_WIDTH_IN:
            raise ValueError(
                f"a progression plot of at most {max_side_px} px is too small to read; allow "
                f"at least {int(_MIN_WIDTH_IN * dpi)} px (--image-size)"
            )
    fig = Figure(figsize=(width, width * _HEIGHT_IN / _WIDTH_IN), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    distances = np.atleast_2d(np.asarray(final_distance, dtype=float))
    for c, name in enumerate(case_names):
        # Ten colours, then the same colours dashed and dotted: no two lines look alike.
        style = ("-", "--", ":")[(c // 10) % 3]
        ax.plot(evaluations, distances[:, c], label=name, linewidth=1.6, linestyle=style)
    ax.set_xlabel("fitness evaluations in this stage")
    ax.set_ylabel("final distance to target (m)\nlower is better")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    fig.suptitle("Final distance of the best policy so far, on each arena", fontsize=11)
    ax.set_title(
        "best = lowest fitness over all arenas; a line can rise when that policy changes",
        fontsize=9,
        color="#444444",
    )
    ax.legend(title="arena", loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    return fig


def behaviour_png(
    arenas: Sequence[Arena],
    batch: EpisodeBatch,
    names: Sequence[str],
    *,
    max_side_px: int | None = None,
) -> bytes:
    """Arena panels with the trajectory of one policy (row 0 of ``batch``) on each.

    Args:
        arenas: The ``C`` arenas, in the order of the batch columns.
        batch: A ``(1, C)`` episode batch with trajectories.
        names: Panel labels.
        max_side_px: Longest side of the image in pixels (the text keeps its size).
    """
    assert batch.trajectories is not None, "evaluate with trajectories=True"
    trajectories = [batch.trajectories[0, c, :, :2] for c in range(len(arenas))]
    titles = [f"{name}: d = {batch.final_distance[0, c]:.3f} m" for c, name in enumerate(names)]
    return render_arenas(
        list(arenas), trajectories=trajectories, titles=titles, max_side_px=max_side_px
    )
