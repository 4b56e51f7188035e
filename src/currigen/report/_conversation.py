"""The conversation of a run: which stage each message belongs to, and how it is shown.

Transcript entries carry the number of the last *completed* stage (0 before the first). The
feedback after stage ``k`` (a ``feedback`` entry with stage ``k``) is shown in the section of
stage ``k``, after that stage's results; every other entry with stage ``k`` (the answer that
proposes case ``k + 1``, repairs, the opening context) belongs to how case ``k + 1`` was chosen.

Images were sent *before* the text of their message, so they are shown before it. Case strings
inside a message (``eeee|eews|...``) are set in a box exactly one row wide, so that the browser
breaks them only between rows and the text stays exactly what was sent (copy gives it back).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from currigen.report._html import esc, img_file

#: Rows of grid letters joined by '|': at least 5 rows of at least 5 cells each.
_GRID = re.compile(r"[a-z]{5,}(?:\|[a-z]{5,}){4,}")


def read_transcript(run_dir: Path) -> list[dict]:
    """The transcript entries in order; a torn last line becomes an ``unreadable`` entry."""
    path = run_dir / "transcript.jsonl"
    if not path.exists():
        return []
    entries = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip():
            try:
                entries.append(json.loads(line))
            except json.JSONDecodeError:  # a torn last line of an interrupted run
                entries.append(
                    {
                        "role": "system",
                        "kind": "unreadable",
                        "text": line,
                        "stage": entries[-1]["stage"] if entries else 0,
                    }
                )
    return sorted(entries, key=lambda e: e.get("seq", 0))


def is_feedback(entry: dict) -> bool:
    """Whether ``entry`` is the feedback sent after its stage (filed under that stage)."""
    return entry.get("kind") == "feedback" and int(entry.get("stage", 0)) > 0


def proposal_messages(transcript: list[dict], stage: int) -> list[dict]:
    """The messages that led to case ``stage``: everything after stage ``stage - 1`` but its
    feedback."""
    return [e for e in transcript if e.get("stage") == stage - 1 and not is_feedback(e)]


def feedback_messages(transcript: list[dict], stage: int) -> list[dict]:
    """The feedback sent after ``stage``."""
    return [e for e in transcript if e.get("stage") == stage and is_feedback(e)]


def later_messages(transcript: list[dict], last: int) -> list[dict]:
    """Messages after the last recorded stage that no stage section shows (an unfinished
    next turn of an interrupted run)."""
    return [
        e
        for e in transcript
        if e.get("stage", 0) > last or (e.get("stage", 0) == last and not is_feedback(e))
    ]


def text_html(text: object) -> str:
    """Escaped text in which every case string keeps its rows whole.

    A grid whose rows are all ``w`` cells long sits in an inline box ``w + 1`` characters
    wide (a row and its '|') that breaks anywhere, so each line holds exactly one row. A grid
    with rows of unequal length (an invalid proposal) shows one row per line instead.
    """
    text = "" if text is None else str(text)
    out, last = [], 0
    for match in _GRID.finditer(text):
        out.append(esc(text[last : match.start()]))
        rows = match.group().split("|")
        if len({len(r) for r in rows}) == 1:
            width = len(rows[0]) + 1.3  # room for a row and its '|', never for one more cell
            span = f'<span class="gridtext" style="width:{width}ch">{esc(match.group())}</span>'
            out.append(span)
        else:
            lines = "".join(
                f"<span>{esc(r)}{'|' if i < len(rows) - 1 else ''}</span>"
                for i, r in enumerate(rows)
            )
            out.append(f'<span class="gridtext ragged">{lines}</span>')
        last = match.end()
    out.append(esc(text[last:]))
    return "".join(out)


def _clock(stamp) -> str:
    """A transcript time (Unix seconds) as UTC wall-clock text."""
    if not isinstance(stamp, (int, float)):
        return str(stamp or "")
    import datetime as dt

    return dt.datetime.fromtimestamp(stamp, dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


def _size_note(size: dict | None) -> str | None:
    """ "sent at 1200 x 630 px, 85 KB" for an image size recorded in the transcript."""
    if not size:
        return None
    pixels = f"{size['width']} x {size['height']} px, " if size.get("width") else ""
    return f"sent at {pixels}{size.get('bytes', 0) / 1000:.0f} KB"


def message_html(run_dir: Path, entry: dict) -> str:
    """One message: who, what kind, when, tokens; then its images (sent first), then its text."""
    role = str(entry.get("role", "?"))
    usage = entry.get("usage") or {}
    meta = [
        role,
        str(entry.get("kind", "")),
        f"attempt {entry['attempt']}" if entry.get("attempt") else "",
        _clock(entry.get("time")),
        f"{usage.get('input_tokens', 0)} in / {usage.get('output_tokens', 0)} out tokens"
        if usage
        else "",
    ]
    paths = entry.get("images") or []
    sizes = entry.get("image_sizes") or [None] * len(paths)  # older transcripts have none
    images = "".join(
        img_file(run_dir / p, f"image sent: {Path(p).name}", caption=_size_note(size))
        for p, size in zip(paths, sizes, strict=False)
    )
    images = f'<div class="images">{images}</div>' if images else ""
    return (
        f'<div class="message {esc(role)}"><div class="meta">'
        f"{esc(' · '.join(m for m in meta if m))}</div>{_thinking(entry)}"
        f"{images}<pre>{text_html(entry.get('text', ''))}</pre></div>"
    )


def _thinking(entry: dict) -> str:
    """The model's extended thinking before its answer, folded (issue 8, owner llm)."""
    thinking = entry.get("thinking")
    if not thinking:
        return ""
    return (
        f'<details class="thinking"><summary>thinking ({len(thinking):,} characters)</summary>'
        f"<pre>{esc(thinking)}</pre></details>"
    )


def messages_html(run_dir: Path, entries: list[dict]) -> str:
    return "".join(message_html(run_dir, e) for e in entries)
