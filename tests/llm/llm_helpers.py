"""Constants and helpers shared by the provider tests."""

from __future__ import annotations

import struct
import zlib

SECRET = "sk-test-SECRET-0123456789abcdef"
KEY_ENV = "CURRIGEN_TEST_KEY"


class SleepRecorder:
    """Stands in for ``time.sleep``: records the delays and returns at once."""

    def __init__(self) -> None:
        self.delays: list[float] = []

    def __call__(self, seconds: float) -> None:
        self.delays.append(seconds)


def tiny_png(width: int = 2, height: int = 2, shade: int = 0) -> bytes:
    """A valid grayscale PNG, built by hand so the tests need no imaging library."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    rows = b"".join(b"\x00" + bytes([shade]) * width for _ in range(height))
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(rows))
        + chunk(b"IEND", b"")
    )
