"""Write a table as CSV, Markdown and LaTeX side by side (no tabulate/jinja2 needed)."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from currigen._atomic import atomic_write_text

_LATEX_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}


def _cell(value: object) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if math.isnan(value):
            return "NaN"
        return f"{value:.3g}" if abs(value) < 1e-3 and value != 0 else f"{value:.3f}"
    if value is None or value is pd.NA:
        return ""
    return str(value)


def latex_escape(text: str) -> str:
    """Escape LaTeX special characters."""
    return "".join(_LATEX_SPECIAL.get(c, c) for c in text)


def to_markdown(frame: pd.DataFrame, *, index: bool = False) -> str:
    """A GitHub-flavoured Markdown table."""
    data = frame.reset_index() if index else frame
    header = [str(c) for c in data.columns]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for row in data.itertuples(index=False):
        lines.append("| " + " | ".join(_cell(v).replace("|", "\\|") for v in row) + " |")
    return "\n".join(lines) + "\n"


def to_latex(frame: pd.DataFrame, *, index: bool = False, caption: str = "") -> str:
    """A ``booktabs`` tabular (wrapped in a table environment when ``caption`` is given)."""
    data = frame.reset_index() if index else frame
    cols = "l" * len(data.columns)
    body = [
        r"\begin{tabular}{" + cols + "}",
        r"\toprule",
        " & ".join(latex_escape(str(c)) for c in data.columns) + r" \\",
        r"\midrule",
    ]
    for row in data.itertuples(index=False):
        body.append(" & ".join(latex_escape(_cell(v)) for v in row) + r" \\")
    body += [r"\bottomrule", r"\end{tabular}"]
    if caption:
        body = [
            r"\begin{table}",
            r"\centering",
            r"\caption{" + latex_escape(caption) + "}",
            *body,
            r"\end{table}",
        ]
    return "\n".join(body) + "\n"


def write_table(
    frame: pd.DataFrame, stem: Path, *, title: str, notes: str = "", index: bool = False
) -> list[Path]:
    """Write ``stem.csv``, ``stem.md`` (with title and notes) and ``stem.tex``."""
    stem.parent.mkdir(parents=True, exist_ok=True)
    csv, md, tex = (stem.with_suffix(s) for s in (".csv", ".md", ".tex"))
    atomic_write_text(csv, frame.to_csv(index=index))
    text = f"# {title}\n\n" + to_markdown(frame, index=index)
    if notes:
        text += f"\n{notes}\n"
    atomic_write_text(md, text)
    atomic_write_text(tex, to_latex(frame, index=index, caption=title))
    return [csv, md, tex]
