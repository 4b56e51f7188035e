"""The manual teacher (``manual``): you carry the messages to a chat window, as in the paper.

For every request it prints the prompt in the terminal and writes it to
``RUN_DIR/manual/stage_XX_prompt.md`` (corrections: ``stage_XX_try_N_prompt.md``), writes the
images next to it and lists their paths, then waits for the reply: pasted into the terminal
(blank lines allowed; it ends at a line holding only ``END``, or at end of input), or saved to the
``..._response.txt`` file it names, whichever comes first. A response file that already exists is
used at once, so answers can be prepared ahead or kept for a rerun. When standard input is closed
and no response file is waiting, it stops at once and names the file to write, instead of
waiting hours for its timeout.

The first prompt starts with the system prompt, if the preset has one, because chat windows have
none.
"""

from __future__ import annotations

import io
import select
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from pydantic import Field

from currigen._atomic import atomic_write_bytes, atomic_write_text
from currigen.curriculum import TeacherError, TeacherOptions
from currigen.llm import Message
from currigen.teachers._chat import Answer, ChatTeacher, Turn
from currigen.teachers._chat_options import ChatOptions

DEFAULT_TIMEOUT_S = 6 * 3600.0
END_MARK = "END"
"""A line holding only this ends a pasted reply."""

GUIDE = f"""\
The manual teacher (--teacher manual): you carry the messages between currigen and a chat
window yourself, by copy and paste, as the paper's authors did. The prompts are the paper's
(--prompt paper, the default) unless you choose another preset.

\b
  1. Start the run, e.g.
       currigen run --teacher manual --feedback npb --out RUN
  2. currigen prints the first prompt and saves it to
     RUN/manual/stage_01_prompt.md. Paste it into a new conversation
     with your model; keep that one conversation for the whole run.
  3. From the second request on it also lists the images of the
     feedback (the progression plot, then the behaviour picture).
     Attach them to the same message, in that order.
  4. Copy the model's whole reply and paste it into the terminal, then
     type {END_MARK} on a line of its own (blank lines inside the reply are
     fine), or press Ctrl-D. Or save the reply to the ..._response.txt
     file named on screen; it is read as soon as it is saved.
  5. currigen checks the reply. If it cannot be used, the terminal says
     why and prints a correction to send in the same conversation (it
     has its own file, stage_XX_try_N_prompt.md).
  6. Repeat until the last stage; the report is written at the end.

Interrupted? Finished stages are kept: `currigen resume RUN` continues, and replies already
saved as response files are used without asking again. With standard input closed (a script,
`< /dev/null`), currigen stops at the first reply it finds no response file for, and names
that file.
"""


class StdinClosed(TeacherError):
    """No reply can be pasted and none was saved: the message names the file to write."""


class FileAnswerer:
    """Prints and writes each prompt, then reads the reply from the terminal or a response file.

    Args:
        folder: Where prompts, images and responses live (``RUN_DIR/manual``).
        stdin: Where pasted replies come from. A stream at end of input counts as closed: the
            answerer then stops at once unless a response file is there. ``None`` reads
            response files only, waiting up to ``timeout_s``.
        out: Where the prompts and instructions are printed.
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
        self._stdin_closed = False

    def answer(self, system: str, messages: Sequence[Message], *, turn: Turn) -> Answer:
        self.folder.mkdir(parents=True, exist_ok=True)
        prefix = f"stage_{turn.stage:02d}" + ("" if turn.attempt == 1 else f"_try_{turn.attempt}")
        last = messages[-1]
        text = last.text
        if len(messages) == 1 and system.strip():
            text = f"{system.strip()}\n\n---\n\n{last.text}"
        prompt = self.folder / f"{prefix}_prompt.md"
        atomic_write_text(prompt, text)
        images = []
        for i, image in enumerate(last.images, start=1):
            label = turn.image_labels[i - 1] if i <= len(turn.image_labels) else "image"
            path = self.folder / f"{prefix}_image_{i}_{label}.png"
            atomic_write_bytes(path, image.png)
            images.append(path)
        response = self.folder / f"{prefix}_response.txt"
        started = time.perf_counter()
        ready = self._saved(response)
        if ready is not None:
            self._say(f"\n== stage {turn.stage}: using the saved reply {response} ==")
            return Answer(ready, latency_s=0.0)
        self._instruct(turn, text, prompt, images, response)
        reply = self._wait(response, turn)
        return Answer(reply, latency_s=time.perf_counter() - started)

    # terminal -----------------------------------------------------------------------------
    def _say(self, text: str) -> None:
        print(text, file=self.out, flush=True)

    def _instruct(
        self, turn: Turn, text: str, prompt: Path, images: list[Path], response: Path
    ) -> None:
        rule = "=" * 72
        if turn.kind == "repair":
            head = f"stage {turn.stage}: correction {turn.attempt - 1}"
            why = turn.reason or "the reply could not be used"
            lines = [
                "",
                rule,
                f"{head}: the last reply was not accepted, because:",
                *(f"  - {line}" for line in why.splitlines()),
                "Send the model this correction, in the same conversation:",
            ]
        else:
            what = "the first case" if turn.kind in ("context", "static") else "the next case"
            lines = ["", rule, f"stage {turn.stage}: {what}. Send the model this prompt:"]
        lines += [rule, text.rstrip(), rule, f"(the prompt is also saved in {prompt})"]
        if images:
            lines.append("Attach these images to the same message, in this order:")
            lines += [f"  {i}. {p}" for i, p in enumerate(images, start=1)]
        lines.append(
            f"Then paste the model's whole reply here and end it with a line holding only "
            f"{END_MARK} (or press Ctrl-D),\nor save the reply to {response}"
        )
        self._say("\n".join(lines))

    # waiting ------------------------------------------------------------------------------
    def _wait(self, response: Path, turn: Turn) -> str:
        deadline = time.monotonic() + self.timeout_s
        while True:
            saved = self._saved(response, settle_s=self.poll_s)
            if saved is not None:
                return saved
            pasted = self._read_pasted()
            if pasted:
                response.write_text(pasted, encoding="utf-8")
                return pasted
            if self._stdin_closed:
                saved = self._saved(response, settle_s=self.poll_s)
                if saved is not None:
                    return saved
                raise StdinClosed(
                    f"standard input is closed, so no reply for stage {turn.stage} can be "
                    f"pasted; save the model's reply to {response} and continue with "
                    f"`currigen resume {self.folder.parent}`"
                )
            if time.monotonic() > deadline:
                raise TeacherError(
                    f"no reply for stage {turn.stage} within {self.timeout_s:g} s; save it to "
                    f"{response} and continue with `currigen resume {self.folder.parent}`"
                )
            time.sleep(self.poll_s)

    def _saved(self, response: Path, *, settle_s: float = 0.0) -> str | None:
        """The response file's text once it is complete (its size stays put for ``settle_s``)."""
        if not response.exists():
            return None
        size = response.stat().st_size
        if settle_s:
            time.sleep(settle_s)  # an editor may still be writing it
            if not response.exists() or response.stat().st_size != size:
                return None
        text = response.read_text(encoding="utf-8")
        return text if text.strip() else None

    def _read_pasted(self) -> str | None:
        """A reply pasted on ``stdin``: lines up to one holding only ``END``, or to EOF."""
        if self.stdin is None or self._stdin_closed or not self._stdin_ready():
            return None
        lines: list[str] = []
        while True:
            line = self.stdin.readline()
            if not line:  # end of input: this reply is done, and no later one can come
                self._stdin_closed = True
                break
            if line.strip() == END_MARK:
                break
            if lines or line.strip():  # blank lines before the reply are skipped
                lines.append(line)
        text = "".join(lines).strip()
        return text + "\n" if text else None

    def _stdin_ready(self) -> bool:
        try:
            fileno = self.stdin.fileno()
        except (OSError, ValueError, AttributeError, io.UnsupportedOperation):
            return True  # an in-memory stream never blocks
        try:
            ready, _, _ = select.select([fileno], [], [], 0)
        except (OSError, ValueError):
            return True  # a platform whose select() takes no files: read, blocking
        return bool(ready)


class ManualOptions(ChatOptions):
    """Options of the manual teacher: the prompt preset, and how long to wait for a reply."""

    timeout_s: float = Field(
        DEFAULT_TIMEOUT_S,
        gt=0,
        description="seconds to wait for one pasted or saved reply (--manual-timeout)",
    )


class ManualTeacher(ChatTeacher):
    """The interactive protocol with a person relaying the messages."""

    name = "manual"
    needs_feedback = True


def _terminal_input() -> TextIO:
    """``sys.stdin``, or an empty stream (closed input) when the process has none."""
    stream = sys.stdin
    if stream is None or getattr(stream, "closed", False):
        return io.StringIO("")
    return stream


def make(argument: str | None, options: TeacherOptions) -> ManualTeacher:
    """Registry factory for ``manual``."""
    if options.run_dir is None:
        raise TeacherError(
            "the manual teacher writes its prompts into the run directory; run it "
            "through run_curriculum or `currigen run --out DIR`"
        )
    own = ManualOptions.of(options, "manual")
    answerer = FileAnswerer(
        Path(options.run_dir) / "manual", stdin=_terminal_input(), timeout_s=own.timeout_s
    )
    return ManualTeacher(answerer, run_dir=options.run_dir, source="manual", prompt=own.prompt)
