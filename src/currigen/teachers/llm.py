"""The interactive LLM teacher (``llm``): one conversation with a chat model per run.

The model gets the contextualization first, then after every stage the feedback of the run's
modality (design §1): numbers (``n``), plus the progression plot (``np``), plus the behaviour image
(``npb``), sent as real image parts. A rejected case goes back as a repair turn that names every
problem. Every message is recorded in the run's transcript, so ``restore`` continues the same
conversation after a crash without asking anything twice.

The provider comes from the teacher's ``provider`` option (``--provider`` and ``--model`` on the
command line; :class:`~currigen.teachers._chat_options.LLMOptions`), through
:func:`currigen.llm.make_provider`; the API key is read from the environment only.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from currigen.curriculum import CaseProblem, TeacherError, TeacherOptions
from currigen.llm import (
    ChatProvider,
    LLMError,
    Message,
    ProviderSettings,
    ResponseTooLarge,
    make_provider,
)
from currigen.teachers._chat import Answer, ChatTeacher, Turn
from currigen.teachers._chat_options import LLMOptions


class ProviderAnswerer:
    """Answers through a chat provider; an API failure becomes a :class:`TeacherError`.

    Args:
        provider: The provider (built by :func:`currigen.llm.make_provider`).
        settings: Its settings, for prices and messages.
    """

    def __init__(self, provider: ChatProvider, settings: ProviderSettings):
        self.provider = provider
        self.settings = settings

    def answer(self, system: str, messages: Sequence[Message], *, turn: Turn) -> Answer:
        s = self.settings
        try:
            done = self.provider.complete(system, messages)
        except ResponseTooLarge:
            # The reply is unread; keep the turn in the conversation and ask for a short one.
            limit = f"{s.max_response_chars:,}"
            return Answer(
                text=f"[reply not shown: longer than the {limit} characters accepted]",
                problems=(
                    CaseProblem(
                        "too-long",
                        f"your reply was longer than the {limit} characters accepted, so it "
                        "was not read; reply with only the JSON object and short reasoning",
                    ),
                ),
                latency_s=0.0,
            )
        except LLMError as exc:
            raise TeacherError(
                f"the {s.provider} model {s.model!r} gave no answer for stage {turn.stage} "
                f"({type(exc).__name__}: {exc}). Everything up to the last completed stage is "
                "saved; continue with `currigen resume RUN_DIR` once the provider answers"
            ) from exc
        usage = done.usage.priced(s.effective_prices)
        return Answer(
            done.text,
            usage,
            done.latency_s,
            finish_reason=done.finish_reason,
            thinking=done.thinking,
        )


class LLMTeacher(ChatTeacher):
    """The interactive teacher of design §1 over any :class:`~currigen.llm.ChatProvider`."""

    name = "llm"
    needs_feedback = True


def provider_settings(options: TeacherOptions, teacher: str) -> ProviderSettings:
    """Validated provider settings from the teacher's options, or an error that says what to
    pass."""
    raw: Mapping[str, Any] | None = LLMOptions.of(options, teacher).provider
    if not raw:
        raise TeacherError(
            f"the {teacher!r} teacher needs a language model: pass --provider and --model "
            "(e.g. --provider anthropic --model claude-sonnet-4-5, or --provider openai "
            "--base-url http://localhost:11434/v1 --model llama3.2-vision for Ollama)"
        )
    try:
        return ProviderSettings(**dict(raw))
    except ValueError as exc:
        raise TeacherError(f"invalid provider settings for the {teacher!r} teacher: {exc}") from exc


def build_provider(
    options: TeacherOptions,
    teacher: str,
    *,
    sleep: Callable[[float], object] | None = None,
) -> tuple[ChatProvider, ProviderSettings]:
    """The provider the options name (SDK imported and key read now, so a run fails early)."""
    settings = provider_settings(options, teacher)
    try:
        provider = make_provider(settings, rng=options.seed, sleep=sleep)
    except LLMError as exc:
        raise TeacherError(f"the {teacher!r} teacher cannot start: {exc}") from exc
    return provider, settings


def make(argument: str | None, options: TeacherOptions) -> LLMTeacher:
    """Registry factory for ``llm``."""
    provider, settings = build_provider(options, "llm")
    answerer = ProviderAnswerer(provider, settings)
    prompt = LLMOptions.of(options, "llm").prompt
    return LLMTeacher(answerer, run_dir=options.run_dir, source="llm", prompt=prompt)
