"""Messages, images and conversation checks."""

from __future__ import annotations

import hashlib

import pytest
from llm_helpers import tiny_png

from currigen.llm import Completion, ImagePart, Message, Usage
from currigen.llm._messages import check_conversation


def test_image_part_is_content_addressed_by_sha256() -> None:
    png = tiny_png()
    image = ImagePart(png)
    assert image.sha256 == hashlib.sha256(png).hexdigest()
    assert image.filename == f"{image.sha256}.png"
    assert ImagePart(tiny_png()) == image


def test_image_part_rejects_bytes_that_are_not_png() -> None:
    with pytest.raises(ValueError, match="PNG"):
        ImagePart(b"<svg xmlns='http://www.w3.org/2000/svg'/>")


def test_image_part_repr_does_not_dump_the_bytes() -> None:
    assert len(repr(ImagePart(tiny_png(64, 64)))) < 80


def test_assistant_messages_cannot_carry_images() -> None:
    with pytest.raises(ValueError, match="Only user messages"):
        Message("assistant", "hi", (ImagePart(tiny_png()),))


def test_messages_and_completions_are_frozen() -> None:
    msg = Message("user", "hi")
    with pytest.raises(AttributeError):
        msg.text = "changed"  # type: ignore[misc]
    done = Completion("t", Usage(1, 2), "m", 0.1, 1, None, "stop")
    with pytest.raises(AttributeError):
        done.text = "changed"  # type: ignore[misc]


@pytest.mark.parametrize(
    ("roles", "match"),
    [
        ((), "at least one"),
        (("assistant",), "role 'assistant'"),
        (("user", "user"), "alternate"),
        (("user", "assistant"), "last message"),
    ],
)
def test_conversation_check_names_the_problem(roles: tuple[str, ...], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        check_conversation([Message(r, "x") for r in roles])  # type: ignore[arg-type]
