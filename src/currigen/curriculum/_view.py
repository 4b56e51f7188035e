"""How people see a domain's results: the words, rules and sizes the report, CLI and estimate use.

A plug-in gives a :class:`DomainView` as ``DomainPlugin.view``. The plug-in's factory builds it
with the run's own optimizer options, so what it says (the fitness sentence, the "solved" rule)
matches the settings the run used. A plug-in without one gets :class:`GenericView`, which says
only what the contract knows: a quality number, lower is better, and a ``solved`` flag.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, Protocol, runtime_checkable

import numpy as np

from currigen.curriculum._cases import Domain

Picture = Literal["progression", "behaviour"]
"""A feedback picture: the progression plot, or the behaviour sheet of a bag of cases."""


@dataclass(frozen=True)
class SolvedRule:
    """What "solved" means in a domain, for people and for the report's figures.

    Attributes:
        word: Past participle for counts, e.g. ``"reached"`` (``3 of 8 reached``).
        sentence: The definition of solved and of the fitness f, from the run's settings.
        threshold: The quality below which a case is solved, when solved is such a threshold.
        short: Legend text of that threshold's line in a figure.
    """

    word: str
    sentence: str
    threshold: float | None = None
    short: str = ""


@dataclass(frozen=True)
class GlossaryEntry:
    """One input a policy reads: its name, the range it takes and what it means."""

    name: str
    range_text: str
    meaning: str


@dataclass(frozen=True)
class SolutionView:
    """A saved policy as people read it (the report's headline shows it).

    Attributes:
        lines: The policy as wrapped monospace lines (``a' = ...``).
        latex: Its right-hand side in LaTeX, or None.
        lhs: The name of the output, typeset before ``=`` with ``latex``.
        about: A sentence on how the form was obtained and where it is exact.
        conventions: How to read the form (operators, the output), one sentence each.
        glossary_title: The sentence above the glossary (or the note when it is empty).
        glossary: The inputs the policy reads, in input order.
        notes: How the inputs are scaled, one sentence each (shown under the glossary).
    """

    lines: tuple[str, ...]
    latex: str | None = None
    lhs: str = ""
    about: str = ""
    conventions: tuple[str, ...] = ()
    glossary_title: str = ""
    glossary: tuple[GlossaryEntry, ...] = ()
    notes: tuple[str, ...] = ()


@runtime_checkable
class DomainView(Protocol):
    """What a domain tells people about its numbers and policies.

    Attributes:
        case_noun: What a case is called (``arena``), as in ``DomainDescription.case_noun``.
        quality_label: The quality's short name in progress lines (``d(600)``).
        quality_heading: The run table's column of the mean quality (``mean d(600)``).
        fitness_legend: One line under the run table saying what f and quality are.
    """

    case_noun: str
    quality_label: str
    quality_heading: str
    fitness_legend: str

    def solved_rule(self) -> SolvedRule:
        """The definition of a solved case and of the fitness, from the run's settings."""
        ...

    def solution_view(self, policy: Path, *, width: int) -> SolutionView:
        """The saved policy in ``policy`` (a run's ``best.json``), lines wrapped at ``width``.

        Raises:
            ValueError: the file holds no policy this domain can show; the message says why.
        """
        ...

    def case_html(self, text: str) -> str | None:
        """The case ``text`` drawn as an HTML fragment for the report (every piece of text in
        it escaped: a teacher wrote it), or None to show the text as it is."""
        ...

    def picture_size(
        self, picture: Picture, n_cases: int, *, max_side_px: int | None
    ) -> tuple[int, int] | None:
        """``(width, height)`` in pixels of a feedback picture of ``n_cases`` cases, as the
        optimizer draws it (None when unknown)."""
        ...

    def typical_cases(self, n: int) -> list[Any]:
        """``n`` cases of the size a teacher writes (for estimates and timing); never the
        held-out test cases."""
        ...


class GenericView:
    """The view of a domain that gives none: neutral words, sizes unknown, random cases.

    Args:
        name: The domain's name.
        domain: The domain, for :meth:`typical_cases` (None: it has none to offer).
    """

    quality_label = "quality"
    quality_heading = "mean quality"
    fitness_legend = "f: the domain's fitness; quality: the number the teacher is shown"

    def __init__(self, name: str, domain: Domain | None = None) -> None:
        self.name = name
        self.domain = domain
        self.case_noun = "case" if domain is None else domain.describe().case_noun

    def one_time_setup_s(self) -> float | None:
        """Seconds of one-time work (a JIT compilation) the first stage of a process will
        include, or None when there is none. Optional: a view without it has none."""
        return None

    def solved_rule(self) -> SolvedRule:
        return SolvedRule(
            word="solved",
            sentence=(
                f"Solved as the {self.name} domain defines it; f is its fitness (lower is better)."
            ),
        )

    def solution_view(self, policy: Path, *, width: int) -> SolutionView:
        raise ValueError(f"the {self.name} domain gives no readable form of its policies")

    def case_html(self, text: str) -> str | None:
        return None

    def picture_size(
        self, picture: Picture, n_cases: int, *, max_side_px: int | None
    ) -> tuple[int, int] | None:
        return None

    def typical_cases(self, n: int) -> list[Any]:
        if self.domain is None:
            return []
        from currigen.curriculum._feedback import case_name

        rng = np.random.default_rng(0)
        return [self.domain.random_case(rng, name=case_name(i)) for i in range(n)]
