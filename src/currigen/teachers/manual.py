"""The manual teacher (``manual``): you carry the messages to a chat window, as in the paper.

For every request it writes the prompt to ``RUN_DIR/manual/stage_XX_prompt.md`` (corrections:
``stage_XX_try_N_prompt.md``) and the images next to it, prints their paths, and waits for the
answer: pasted into the terminal (ended by an empty line or end of input), or saved to the
``..._response.txt`` file named in the instructions, whichever comes first. A response file that
already exists is used at once, so answers can be prepared ahead or kept for a rerun.

The first prompt starts with the role text, because chat windows have no system prompt.
"""

from __future__ import annotations

import os
import select
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from currigen.curriculum import TeacherError, TeacherOptions
from currigen.llm import Message
from currigen.teachers._chat import Answer, ChatTeacher, Turn

DEFAULT_TIMEOUT_S = 6 * 3600.0


class FileAnswerer:
    """Writes prompt files and reads the reply from the terminal or a response file.

    Args:
        folder: Where prompts, images and responses live (``RUN_DIR/manual``).
        stdin: Where pasted replies come from; None reads response files only.
        out: Where the instructions are printed.
        timeout_s: How long to wait for one reply, in seconds.
        poll_s: How often to look for the response file, in seconds.
    """

    def __init__(
        self,
        folder: Path,
        *,
        stdin: TextIO | None = None,
        out: TextIO | None = None,
        timeout_s: float = DEFAULT_TIMEOUT_S,
        poll_s: float = 0.5,
    ):
        self.folder = Path(folder)
        self.stdin = stdin
        self.out = out or sys.stdout
        self.timeout_s = timeout_s
        self.poll_s = poll_s

    def answer(self, system: str, messages: Sequence[Message], *, turn: Turn) -> Answer:
        self.folder.mkdir(parents=True, exist_ok=True)
        prefix = f"stage_{turn.stage:02d}" + ("" if turn.attempt == 1 else f"_try_{turn.attempt}")
        last = messages[-1]
        text = last.text if len(messages) > 1 else f"{system.strip()}\n\n---\n\n{last.text}"
        prompt = self.folder / f"{prefix}_prompt.md"
        prompt.write_text(text, encoding="utf-8")
        images = []
        for i, image in enumerate(last.images, start=1):
            label = turn.image_labels[i - 1] if i <= len(turn.image_labels) else "image"
            path = self.folder / f"{prefix}_image_{i}_{label}.png"
            path.write_bytes(image.png)
            images.append(path)
        response = self.folder / f"{prefix}_response.txt"
        self._instruct(turn, prompt, images, response)
        started = time.perf_counter()
        reply = self._wait(response, turn)
        return Answer(reply, latency_s=time.perf_counter() - started)

    def _instruct(self, turn: Turn, prompt: Path, images: list[Path], response: Path) -> None:
        what = "a correction" if turn.kind == "repair" else "the next case"
        lines = [
            "",
            f"== stage {turn.stage}: {what} ==",
            f"1. Paste the prompt into your chat: {prompt}",
        ]
        if images:
            lines.append("2. Attach the images, in this order:")
            lines += [f"     {p}" for p in images]
        lines.append(
            "3. Paste the reply here and end it with an empty line, or save it to:\n"
            f"     {response}"
        )
        print("\n".join(lines), file=self.out, flush=True)

    def _wait(self, response: Path, turn: Turn) -> str:
        deadline = time.monotonic() + self.timeout_s
        last_size = -1
        while True:
            if response.exists():
                size = response.stat().st_size
                # Wait one poll for the size to settle: an editor may still be writing it.
                if size > 0 and size == last_size:
                    return response.read_text(encoding="utf-8")
                last_size = size
            pasted = self._read_pasted()
            if pasted:
                response.write_text(pasted, encoding="utf-8")
                return pasted
            if time.monotonic() > deadline:
                raise TeacherError(
                    f"no reply for stage {turn.stage} within {self.timeout_s:g} s; save it to "
                    f"{response} and continue with `currigen resume RUN_DIR`"
                )
            time.sleep(self.poll_s)

    def _read_pasted(self) -> str | None:
        """A reply pasted on ``stdin`` (lines until an empty line or EOF), if one is waiting."""
        if self.stdin is None:
            return None
        try:
            ready, _, _ = select.select([self.stdin], [], [], 0)
        except (OSError, ValueError, TypeError):
            self.stdin = None  # not a real stream (e.g. under a test runner)
            return None
        if not ready:
            return None
        lines: list[str] = []
        while True:
            line = self.stdin.readline()
            if not line:  # EOF
                self.stdin = None
                break
            if not line.strip():
                if lines:
                    break
                continue
            lines.append(line)
        return "".join(lines) or None


class ManualTeacher(ChatTeacher):
    """The interactive protocol with a person relaying the messages."""

    name = "manual"
    needs_feedback = True


def make(argument: str | None, options: TeacherOptions) -> ManualTeacher:
    """Registry factory for ``manual``."""
    if options.run_dir is None:
        raise TeacherError(
            "the manual teacher writes its prompts into the run directory; run it "
            "through run_curriculum or `currigen run --out DIR`"
        )
    stdin = sys.stdin if sys.stdin is not None and os.isatty(sys.stdin.fileno()) else None
    answerer = FileAnswerer(Path(options.run_dir) / "manual", stdin=stdin)
    return ManualTeacher(answerer, run_dir=options.run_dir, source="manual")
