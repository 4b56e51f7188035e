"""The final policy as its domain shows it: wrapped text, typeset when short, explained.

The domain's view (:meth:`currigen.curriculum.DomainView.solution_view`) gives the form; for
navigation it is the exact formula on the inputs the robot can sense. It is shown as wrapped
monospace text (always), as a matplotlib mathtext image when it has LaTeX and fits the page,
and as LaTeX to copy; the conventions and the glossary of the inputs it reads follow.
"""

from __future__ import annotations

import io
import json
import logging
from pathlib import Path

from currigen.curriculum import DomainView, SolutionView
from currigen.report._html import esc, img

logger = logging.getLogger("currigen.report")

#: Wrap width of the text form, in characters (fits the page at the report's font size).
WRAP_COLUMNS = 96

#: A typeset formula wider than this (pixels at 100 dpi) would be shrunk unreadably: text only.
_MAX_TYPESET_PX = 1050
_MAX_TYPESET_CHARS = 600


def typeset_png(latex: str, *, lhs: str = "") -> bytes | None:
    """``lhs = latex`` drawn by matplotlib's mathtext, or None if too wide or unparsable."""
    if len(latex) > _MAX_TYPESET_CHARS:
        return None
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 1), dpi=100)
    FigureCanvasAgg(fig)  # a bare Figure: no pyplot state, no GUI backend
    math = f"{lhs} = {latex}" if lhs else latex
    text = fig.text(0, 0, f"${math}$", fontsize=15)
    try:
        box = text.get_window_extent(renderer=fig.canvas.get_renderer())
    except ValueError as exc:  # mathtext cannot parse it
        logger.info("formula not typeset: %s", exc)
        return None
    if box.width > _MAX_TYPESET_PX:
        return None
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight", pad_inches=0.08)
    return buf.getvalue()


def _glossary(view: SolutionView) -> str:
    if not view.glossary:
        return f'<p class="note">{esc(view.glossary_title)}</p>' if view.glossary_title else ""
    entries = "".join(
        f'<div class="entry"><code>{esc(i.name)}</code> <span class="range">{esc(i.range_text)}'
        f"</span> {esc(i.meaning)}</div>"
        for i in view.glossary
    )
    notes = "".join(f"<li>{esc(s)}</li>" for s in view.notes)
    return (
        f'<p class="glossary-title">{esc(view.glossary_title)}</p>'
        f'<div class="glossary">{entries}</div><ul class="note">{notes}</ul>'
    )


def formula_block(best_path: Path, domain: DomainView) -> str:
    """The policy in ``best_path`` as ``domain`` shows it, or a note saying why there is none."""
    if not best_path.exists():
        return '<p class="note">no best.json yet: no stage has finished</p>'
    try:
        view = domain.solution_view(best_path, width=WRAP_COLUMNS)
    except ValueError as exc:  # another genotype, or a damaged file: show what is there
        return _raw_policy(best_path, str(exc))
    typeset = typeset_png(view.latex, lhs=view.lhs) if view.latex else None
    conventions = "".join(f"<li>{esc(c)}</li>" for c in view.conventions)
    latex = (
        f"<details><summary>LaTeX</summary><pre>{esc(view.latex)}</pre></details>"
        if view.latex
        else ""
    )
    return (
        '<div class="formula">'
        + (img(typeset, "the formula of s*, typeset") if typeset else "")
        + f'<pre class="formula-text">{esc(chr(10).join(view.lines))}</pre>'
        + (f'<p class="note">{esc(view.about)}</p>' if view.about else "")
        + latex
        + (f'<ul class="note">{conventions}</ul>' if view.conventions else "")
        + _glossary(view)
        + "</div>"
    )


def _raw_policy(path: Path, why: str) -> str:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        data = None
    shown = data.get("formula") if isinstance(data, dict) else None
    note = f'<p class="note">no readable formula: {esc(why)}</p>'
    return note + (f'<pre class="formula-text">{esc(shown)}</pre>' if shown else "")
