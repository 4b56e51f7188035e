"""HTML building blocks: escaping, inlined images, tables, grids, and the page shell.

All text that comes from a run (model answers, errors, configuration values) goes through
``esc``: a language model's answer is untrusted and must never become markup.
"""

from __future__ import annotations

import base64
import html
import math
from collections.abc import Iterable, Mapping, Sequence
from importlib import resources
from pathlib import Path
from string import Template

import currigen


def esc(value: object) -> str:
    """HTML-escape ``str(value)``, quotes included."""
    return html.escape("" if value is None else str(value), quote=True)


def data_uri(data: bytes, mime: str = "image/png") -> str:
    """A ``data:`` URI, so the report needs no side files and makes no requests."""
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def img(data: bytes | None, alt: str, *, caption: str | None = None) -> str:
    """An inlined PNG in a figure (empty string when ``data`` is None)."""
    if data is None:
        return ""
    cap = f"<figcaption>{esc(caption)}</figcaption>" if caption else ""
    return f'<figure><img src="{data_uri(data)}" alt="{esc(alt)}">{cap}</figure>'


def img_file(path: Path, alt: str, *, caption: str | None = None) -> str:
    """An inlined image file; a visible note when it is missing."""
    if not path.is_file():
        return f'<p class="note">missing image: {esc(path.name)}</p>'
    mime = "image/svg+xml" if path.suffix == ".svg" else "image/png"
    cap = f"<figcaption>{esc(caption)}</figcaption>" if caption else ""
    src = data_uri(path.read_bytes(), mime)
    return f'<figure><img src="{src}" alt="{esc(alt)}">{cap}</figure>'


def fmt(value: object) -> str:
    """A table cell: floats with 3 decimals, NaN/None as an empty-looking dash."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return "NaN" if math.isnan(value) else f"{value:.3f}"
    return str(value)


def table(rows: Iterable[Sequence[object]], header: Sequence[str], *, caption: str = "") -> str:
    """A table from rows of values (escaped); numbers are right-aligned."""
    head = "".join(f"<th>{esc(h)}</th>" for h in header)
    body = []
    for row in rows:
        cells = []
        for v in row:
            cls = ' class="num"' if isinstance(v, int | float) and not isinstance(v, bool) else ""
            cells.append(f"<td{cls}>{esc(fmt(v))}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    cap = f"<caption>{esc(caption)}</caption>" if caption else ""
    return (
        f'<div class="scroll"><table>{cap}<thead><tr>{head}</tr></thead>'
        f"<tbody>{''.join(body)}</tbody></table></div>"
    )


def frame_table(frame, *, index: bool = False, caption: str = "") -> str:
    """A table from a pandas DataFrame."""
    data = frame.reset_index() if index else frame
    rows = [[_py(v) for v in row] for row in data.itertuples(index=False)]
    return table(rows, [str(c) for c in data.columns], caption=caption)


def _py(value: object) -> object:
    if hasattr(value, "item") and not isinstance(value, str):
        try:
            return value.item()
        except (ValueError, AttributeError):
            return value
    return None if value is not None and str(value) == "<NA>" else value


def mapping_table(data: Mapping[str, object]) -> str:
    """A two-column key/value table."""
    return table(
        ([k, v if isinstance(v, str | int | float) else str(v)] for k, v in data.items()),
        ["field", "value"],
    )


def case_html(text: str, view) -> str:
    """A case as its domain draws it for the report (``view.case_html``), else its text."""
    drawn = view.case_html(text)
    return drawn if drawn is not None else f"<pre>{esc(text)}</pre>"


def toc(entries: Sequence[tuple[str, str, int]]) -> str:
    """A table of contents from ``(anchor id, title, level)``; level-2 entries nest under the
    level-1 entry before them."""
    groups: list[tuple[str, list[str]]] = []
    for anchor, title, level in entries:
        link = f'<a href="#{esc(anchor)}">{esc(title)}</a>'
        if level > 1 and groups:
            groups[-1][1].append(f"<li>{link}</li>")
        else:
            groups.append((link, []))
    items = "".join(
        f"<li>{link}" + (f"<ol>{''.join(children)}</ol>" if children else "") + "</li>"
        for link, children in groups
    )
    return f'<nav class="toc" id="contents"><h2>Contents</h2><ol>{items}</ol></nav>'


def status(value: str) -> str:
    """A coloured status word."""
    return f'<span class="status-{esc(value)}">{esc(value)}</span>'


def page(title: str, subtitle: str, body: str) -> str:
    """The whole document: template and stylesheet are package data, inlined."""
    files = resources.files("currigen.report")
    template = Template(files.joinpath("page.html").read_text(encoding="utf-8"))
    css = files.joinpath("report.css").read_text(encoding="utf-8")
    return template.substitute(
        title=esc(title),
        subtitle=esc(subtitle),
        body=body,
        css=css,
        version=esc(currigen.__version__),
    )
