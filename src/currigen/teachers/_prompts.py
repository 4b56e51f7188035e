"""Message templates (``currigen/prompts/*.md``) filled from the domain and the stage feedback.

Templates use :class:`string.Template` (``${name}``) so they need no dependency, and are filled
with :meth:`~string.Template.substitute`, so a missing value fails loudly in tests instead of
leaking ``${name}`` to a model. Everything domain-specific comes from the
:class:`~currigen.curriculum.DomainDescription`; nothing here knows about arenas.

Files: ``system`` (the role), ``brief`` (task, quality, case format; shared by ``context`` and
``static``), ``context`` with the feedback explanation built from ``context_n``, ``context_np``
and ``context_npb`` (each modality adds to the previous one), ``feedback_n|np|npb``,
``reminder`` (the format restated in every later message), ``repair`` and ``static``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from functools import cache
from importlib import resources
from string import Template

from currigen.curriculum import (
    CaseProblem,
    CaseRejection,
    DomainDescription,
    Feedback,
    StageFeedback,
)

QUALITY_DECIMALS = 3
"""Every quality is shown with this many decimals (millimetres for navigation)."""

_MODALITY_PARTS: dict[str, tuple[str, ...]] = {
    "n": ("context_n",),
    "np": ("context_n", "context_np"),
    "npb": ("context_n", "context_np", "context_npb"),
}


@cache
def template(name: str) -> Template:
    """The template ``prompts/<name>.md``."""
    path = resources.files("currigen") / "prompts" / f"{name}.md"
    return Template(path.read_text(encoding="utf-8"))


def fill(name: str, **values: object) -> str:
    """Fill template ``name``; raises ``KeyError`` naming a value the template needs."""
    return template(name).substitute({k: str(v) for k, v in values.items()}).strip() + "\n"


def quality(value: float) -> str:
    """A quality number as every message shows it."""
    return f"{value:.{QUALITY_DECIMALS}f}"


def row_separator(description: DomainDescription) -> str:
    """How a case given as a list of rows is joined: the domain example's separator.

    Navigation writes rows joined by ``|``; a domain without one gets newlines.
    """
    return "|" if "|" in description.example else "\n"


def case_name(index: int) -> str:
    """``s0`` for the first case (the loop's names)."""
    return f"s{index}"


def _bullets(items: Sequence[str]) -> str:
    return "\n".join(f"- {item}" for item in items) or "- (none)"


class PromptBook:
    """Every message of one run, filled from the domain description.

    Args:
        description: ``domain.describe()``.
        n_stages: Stages of the run (and cases of the curriculum).
        feedback: The run's feedback modality.
    """

    def __init__(self, description: DomainDescription, *, n_stages: int, feedback: Feedback):
        self.d = description
        self.n_stages = n_stages
        self.feedback_mode = feedback
        noun = description.case_noun
        scale = description.scale
        self._common = {
            "case_key": description.case_key,
            "case_noun": noun,
            "a_case_noun": f"{'an' if noun[:1].lower() in 'aeiou' else 'a'} {noun}",
            "case_noun_plural": f"{noun}s",
            "case_noun_plural_cap": f"{noun}s"[:1].upper() + f"{noun}s"[1:],
            "unit": scale.unit,
            "optimal_below": f"{scale.optimal_below:g}",
            "solid_below": f"{scale.solid_below:g}",
            "n_stages": n_stages,
        }

    # first messages ---------------------------------------------------------------------------
    def system(self) -> str:
        """The system prompt: the role."""
        return fill("system", **self._common)

    def _brief(self) -> str:
        d = self.d
        return fill(
            "brief",
            **self._common,
            task=d.task,
            quality=d.quality,
            case_format=d.case_format,
            constraints=_bullets(d.constraints),
            advice=_bullets(d.advice),
        )

    def example_object(self, *, static: bool = False) -> str:
        noun = self.d.case_noun
        obj = {
            self.d.case_key: self.d.example,
            "understood": "No stage has run yet, so there is no feedback to read.",
            "reasoning": f"A simple first {noun}, so that the basic skill is learned before "
            "harder ones build on it.",
        }
        if static:
            obj["understood"] = f"This {noun} trains the basic skill."
            return json.dumps({"cases": [obj]}, indent=2, ensure_ascii=False)
        return json.dumps(obj, indent=2, ensure_ascii=False)

    def context(self) -> str:
        """The contextualization message, asking for the first case."""
        explained = "\n".join(
            fill(part, **self._common) for part in _MODALITY_PARTS[self.feedback_mode]
        ).strip()
        images_too = "" if self.feedback_mode == "n" else " (numbers and images)"
        return fill(
            "context",
            **self._common,
            first_name=case_name(0),
            brief=self._brief().strip(),
            feedback_explained=explained,
            images_too=images_too,
            example_object=self.example_object(),
        )

    def static(self) -> str:
        """The single request of the static teacher: the whole curriculum at once."""
        return fill(
            "static",
            **self._common,
            brief=self._brief().strip(),
            example_object=self.example_object(static=True),
        )

    # later messages ---------------------------------------------------------------------------
    def reminder(self) -> str:
        return fill(
            "reminder", **self._common, constraints_inline="; ".join(self.d.constraints)
        ).strip()

    def feedback(self, fb: StageFeedback) -> tuple[str, tuple[tuple[str, bytes], ...]]:
        """The feedback message after ``fb.stage`` and its labelled PNG images, in order.

        Raises:
            ValueError: the modality needs an image the optimizer did not provide.
        """
        images: list[tuple[str, bytes]] = []
        if self.feedback_mode in ("np", "npb"):
            images.append(("progression", _need(fb.progression_png, "progression", fb.stage)))
        if self.feedback_mode == "npb":
            images.append(("behaviour", _need(fb.behaviour_png, "behaviour", fb.stage)))
        n = len(fb.case_names)
        noun = self.d.case_noun
        rows = "\n".join(
            f"| {name} | {quality(q)} |" for name, q in zip(fb.case_names, fb.quality, strict=True)
        )
        text = fill(
            f"feedback_{self.feedback_mode}",
            **{**self._common, "n_stages": fb.n_stages},
            stage=fb.stage,
            n_cases=f"{n} {noun}" + ("s" if n != 1 else ""),
            names=", ".join(fb.case_names),
            newest_name=fb.case_names[-1],
            newest_quality=quality(fb.newest_quality),
            mean_quality=quality(fb.quality_mean),
            rows=rows,
            next_name=case_name(fb.stage),
            next_stage=fb.stage + 1,
            reminder=self.reminder(),
        )
        return text, tuple(images)

    def repair(
        self,
        rejection: CaseRejection,
        *,
        subject: str | None = None,
        whole_list: bool = False,
        resend: str = "Send the whole JSON object again, corrected.",
    ) -> str:
        """A repair turn naming every problem of the rejected proposal.

        Args:
            rejection: What the loop refused and why.
            subject: Which case is meant ("Your arena s2"); default from the stage.
            whole_list: The static teacher asks for the whole list again.
            resend: The sentence that says what to send back.
        """
        noun = self.d.case_noun
        subject = subject or f"Your {noun} {case_name(rejection.stage - 1)}"
        received = ""
        text = rejection.proposal.case_text
        if text:
            sep = row_separator(self.d)
            rows = text.split(sep) if sep in text else text.splitlines() or [text]
            numbered = "\n".join(f"{i:>2}  {row}" for i, row in enumerate(rows))
            received = (
                f"\nThis is the {noun} as I received it, one row per line, numbered from 0:\n\n"
                f"```\n{numbered}\n```\n"
            )
        reminder = self.reminder()
        if whole_list:
            d = self.d
            reminder = (
                f'Reminder: reply with one JSON object whose key "cases" holds a list of all '
                f'{self.n_stages} objects, each with the keys "{d.case_key}", "understood" and '
                f'"reasoning". Every {noun} must satisfy: ' + "; ".join(d.constraints) + "."
            )
        return fill(
            "repair",
            **self._common,
            subject=subject,
            problems=describe_problems(rejection.problems),
            received=received,
            attempt=rejection.attempt,
            max_attempts=rejection.attempt + rejection.tries_left,
            reminder=reminder,
            resend=resend,
        )


def describe_problems(problems: Sequence[CaseProblem]) -> str:
    """One bullet per problem, with its location unless the message already names it."""
    if not problems:
        return "- it could not be read."
    lines = []
    for p in problems:
        where = p.location
        if where and where.split(",")[0] not in p.message:
            lines.append(f"- {where}: {p.message}")
        else:
            lines.append(f"- {p.message}")
    return "\n".join(lines)


def _need(png: bytes | None, what: str, stage: int) -> bytes:
    if png is None:
        raise ValueError(
            f"the {what} image of stage {stage} is missing, but the run's feedback modality "
            "sends it; check that the optimizer renders it, or run with a modality without it"
        )
    return png
