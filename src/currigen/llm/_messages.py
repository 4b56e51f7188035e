"""Provider-neutral conversation data: images, messages and completions."""

from __future__ import annotations

import base64
import hashlib
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from currigen.llm._usage import Usage

__all__ = ["Completion", "ImagePart", "Message", "check_conversation"]

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@dataclass(frozen=True)
class ImagePart:
    """A PNG image attached to a user message.

    Images are content-addressed (as in simonw/llm): the sha256 of the bytes names the file, so
    a run directory stores each distinct image once.

    Args:
        png: The PNG file's bytes.

    Raises:
        ValueError: If the bytes do not start with the PNG signature.
    """

    png: bytes = field(repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.png, bytes | bytearray) or not self.png.startswith(PNG_SIGNATURE):
            head = bytes(self.png[:8]) if isinstance(self.png, bytes | bytearray) else self.png
            raise ValueError(
                f"ImagePart needs PNG bytes (starting with {PNG_SIGNATURE!r}), got {head!r}. "
                "LLM APIs accept PNG; render figures with format='png'."
            )
        object.__setattr__(self, "png", bytes(self.png))

    @cached_property
    def sha256(self) -> str:
        """Hex sha256 digest of the PNG bytes."""
        return hashlib.sha256(self.png).hexdigest()

    @property
    def filename(self) -> str:
        """Content-addressed file name, ``<sha256>.png``."""
        return f"{self.sha256}.png"

    @property
    def base64(self) -> str:
        """The bytes as standard base64 text, as both APIs expect."""
        return base64.b64encode(self.png).decode("ascii")

    def __repr__(self) -> str:
        return f"ImagePart(sha256={self.sha256[:12]}..., bytes={len(self.png)})"


@dataclass(frozen=True)
class Message:
    """One turn of a conversation.

    Args:
        role: ``"user"`` (the optimizer) or ``"assistant"`` (the teacher).
        text: The turn's text.
        images: PNG images; only user turns may carry images. They are sent before the text.
    """

    role: Literal["user", "assistant"]
    text: str
    images: tuple[ImagePart, ...] = ()

    def __post_init__(self) -> None:
        if self.role not in ("user", "assistant"):
            raise ValueError(f"Message.role must be 'user' or 'assistant', got {self.role!r}.")
        if not isinstance(self.text, str):
            raise TypeError(f"Message.text must be str, got {type(self.text).__name__}.")
        images = tuple(self.images)
        if not all(isinstance(im, ImagePart) for im in images):
            raise TypeError("Message.images must hold ImagePart objects (wrap PNG bytes first).")
        if images and self.role != "user":
            raise ValueError("Only user messages may carry images; assistant turns are text.")
        object.__setattr__(self, "images", images)


@dataclass(frozen=True)
class Completion:
    """One model answer.

    Attributes:
        text: The answer text (all text blocks, concatenated).
        usage: Token counts reported by the server.
        model: The model name the server reports.
        latency_s: Wall-clock seconds of the whole call, retries and backoff included.
        attempts: Number of HTTP requests sent (1 if the first succeeded).
        thinking: Extended-thinking / reasoning text, kept apart from ``text``; ``None`` if none.
        finish_reason: The server's stop reason (``"end_turn"``, ``"stop"``, ``"max_tokens"``,
            ``"length"``...), or ``None`` if it sent none.
    """

    text: str
    usage: Usage
    model: str
    latency_s: float
    attempts: int
    thinking: str | None = None
    finish_reason: str | None = None


def check_conversation(messages: Sequence[Message]) -> None:
    """Check that ``messages`` is a conversation a chat API accepts.

    It must be non-empty, start and end with a user turn, and alternate roles.

    Raises:
        ValueError: Naming the first offending position.
    """
    if not messages:
        raise ValueError("complete() needs at least one message (the user's request).")
    for i, msg in enumerate(messages):
        if not isinstance(msg, Message):
            raise TypeError(f"messages[{i}] is {type(msg).__name__}, expected Message.")
        expected = "user" if i % 2 == 0 else "assistant"
        if msg.role != expected:
            raise ValueError(
                f"messages[{i}] has role {msg.role!r} but {expected!r} was expected: turns must "
                "alternate user/assistant, starting with user."
            )
    if messages[-1].role != "user":
        raise ValueError("The last message must be a user turn (the model answers it).")
