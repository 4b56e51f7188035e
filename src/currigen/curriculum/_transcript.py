"""The conversation log, ``transcript.jsonl``: one JSON object per message, in order.

``stage`` in an entry is the number of the last completed stage when the message was sent: 0 for
the contextualization and the first answer, k for the feedback after stage k and the answer to
it (which is the case of stage k + 1).
"""

from __future__ import annotations

import json
import struct
import time
from collections.abc import Callable, Sequence

from currigen.curriculum._protocols import MessageKind, Role, TranscriptEntry, Usage
from currigen.curriculum._rundir import (
    RunDirectory,
    RunDirectoryError,
    append_jsonl,
    atomic_write_bytes,
)


def _entry_from_json(obj: dict) -> TranscriptEntry:
    usage = obj.get("usage")
    return TranscriptEntry(
        seq=int(obj["seq"]),
        stage=int(obj["stage"]),
        role=obj["role"],
        kind=obj["kind"],
        text=obj["text"],
        images=tuple(obj.get("images") or ()),
        usage=None if usage is None else Usage(**usage),
        attempt=int(obj.get("attempt", 1)),
        time=float(obj.get("time", 0.0)),
        thinking=obj.get("thinking"),
    )


def image_size(data: bytes) -> dict[str, int | None]:
    """``{"width", "height", "bytes"}`` of an image as sent (pixels from a PNG header, else None).

    Recorded beside each image, because providers bill images by their pixels.
    """
    width = height = None
    if data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR" and len(data) >= 24:
        width, height = struct.unpack(">II", data[16:24])
    return {"width": width, "height": height, "bytes": len(data)}


def _text_lines(path) -> list[str]:
    """The lines of ``path``; a last line cut inside a character (a crash mid-write) reads as
    torn, any other byte that is not UTF-8 is damage, reported with the file, line and fix."""
    lines = path.read_bytes().splitlines()
    text = []
    for number, raw in enumerate(lines, start=1):
        try:
            text.append(raw.decode("utf-8"))
        except UnicodeDecodeError as exc:
            if number == len(lines):
                text.append("")  # torn: ignored like a cut JSON line
                break
            raise RunDirectoryError(
                f"{path} line {number} is damaged (byte 0x{raw[exc.start]:02x} at column "
                f"{exc.start + 1} is not UTF-8); it was edited or corrupted on disk. Restore "
                f"the file from a backup, or delete line {number} and every line after it (the "
                "teacher is then asked again from that point) and resume; or start the run "
                "again in a new directory"
            ) from None
    return text


class Transcript:
    """Appends messages to a run's transcript and stores their images once by sha256."""

    def __init__(self, run_dir: RunDirectory):
        self._dir = run_dir
        self._path = run_dir.transcript_path
        self._seq = len(self.entries())

    def append(
        self,
        *,
        stage: int,
        role: Role,
        kind: MessageKind,
        text: str,
        images: Sequence[bytes] = (),
        usage: Usage | None = None,
        attempt: int = 1,
        thinking: str | None = None,
    ) -> None:
        """Record one message (see :class:`currigen.curriculum.TranscriptLog`)."""
        record = {
            "seq": self._seq,
            "stage": int(stage),
            "role": role,
            "kind": kind,
            "text": text,
            "images": [self._dir.store_image(png) for png in images],
            "image_sizes": [image_size(png) for png in images],
            "usage": None
            if usage is None
            else {
                "input_tokens": usage.input_tokens,
                "output_tokens": usage.output_tokens,
                "cost_usd": usage.cost_usd,
            },
            "attempt": int(attempt),
            "time": time.time(),
        }
        if thinking is not None:
            record["thinking"] = thinking
        append_jsonl(self._path, record)
        self._seq += 1

    def entries(self) -> list[TranscriptEntry]:
        """All recorded messages; a torn last line (a crash mid-write) is ignored."""
        if not self._path.exists():
            return []
        entries = []
        for line in _text_lines(self._path):
            try:
                entries.append(_entry_from_json(json.loads(line)))
            except (json.JSONDecodeError, KeyError, TypeError):
                break
        return entries

    def keep_only(self, keep: Callable[[TranscriptEntry], bool]) -> list[TranscriptEntry]:
        """Drop entries of unfinished exchanges (on resume); returns the kept ones."""
        if not self._path.exists():
            return []
        kept_lines, kept = [], []
        for line in _text_lines(self._path):
            try:
                entry = _entry_from_json(json.loads(line))
            except (json.JSONDecodeError, KeyError, TypeError):
                break
            if keep(entry):
                kept.append(entry)
                kept_lines.append(line + "\n")
        atomic_write_bytes(self._path, "".join(kept_lines).encode())
        self._seq = len(kept)
        return kept
