"""The feedback pictures: the progression plot and the behaviour sheet (PNG bytes).

matplotlib is imported inside the functions, so importing the plug-in stays light.
"""

from __future__ import annotations

import io
from collections.abc import Sequence

import numpy as np

from currigen.arena import Arena, render_arenas
from currigen.sim import EpisodeBatch


def progression_png(
    evaluations: np.ndarray, final_distance: np.ndarray, case_names: Sequence[str]
) -> bytes:
    """Quality (final distance of the best-so-far policy) against evaluations, one line per case.

    Args:
        evaluations: ``(I,)`` evaluations after each iteration.
        final_distance: ``(I, C)`` final distance of s* on each case, metres.
        case_names: ``C`` legend labels (``s0, s1, ...``).
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.0), dpi=100)
    ax = fig.add_subplot()
    distances = np.atleast_2d(np.asarray(final_distance, dtype=float))
    for c, name in enumerate(case_names):
        ax.plot(evaluations, distances[:, c], label=name, linewidth=1.6)
    ax.set_xlabel("fitness evaluations in this stage")
    ax.set_ylabel("final distance to target (m), lower is better")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    ax.legend(title="case", loc="upper right", ncols=2 if len(case_names) > 4 else 1)
    ax.set_title("Best-so-far policy on each training case")
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    return buffer.getvalue()


def behaviour_png(arenas: Sequence[Arena], batch: EpisodeBatch, names: Sequence[str]) -> bytes:
    """Arena panels with the trajectory of one policy (row 0 of ``batch``) on each.

    Args:
        arenas: The ``C`` arenas, in the order of the batch columns.
        batch: A ``(1, C)`` episode batch with trajectories.
        names: Panel labels.
    """
    assert batch.trajectories is not None, "evaluate with trajectories=True"
    trajectories = [batch.trajectories[0, c, :, :2] for c in range(len(arenas))]
    titles = [f"{name}: d = {batch.final_distance[0, c]:.3f} m" for c, name in enumerate(names)]
    return render_arenas(list(arenas), trajectories=trajectories, titles=titles)
