"""Domain-side contracts: what a case is, how it fails, and what a teacher is told about it.

Case objects are opaque to the loop (``object``): only the domain looks inside them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

# Defined with the light helpers, so that a domain's parser can raise them cheaply.
from currigen._input_errors import CaseInputError, CaseSetError  # noqa: F401

if TYPE_CHECKING:
    from currigen.curriculum._protocols import StageFeedback


@dataclass(frozen=True)
class CaseProblem:
    """One reason why a case text is not a valid case.

    Attributes:
        code: Short stable identifier, e.g. ``"no-path"`` or ``"missing-key"``.
        message: A sentence that names the problem and how to fix it.
        location: Where it is, in the domain's words (``"row 3, column 7"``), or None.
    """

    code: str
    message: str
    location: str | None = None


class CaseError(CaseInputError):
    """A case text was rejected. ``problems`` says why, one entry per problem."""

    def __init__(self, problems: Sequence[CaseProblem]):
        self.problems: tuple[CaseProblem, ...] = tuple(problems)
        super().__init__("; ".join(p.message for p in self.problems) or "invalid case")


@dataclass(frozen=True)
class QualityScale:
    """How to read a quality value (lower is better in every current domain)."""

    unit: str
    optimal_below: float
    solid_below: float
    lower_is_better: bool = True


@dataclass(frozen=True)
class DomainDescription:
    """What a teacher must know to write cases; prompt templates fill themselves from this.

    Attributes:
        name: Domain name, e.g. ``"navigation"``.
        case_key: JSON key of the case in a response (``"grid"``).
        case_noun: What a case is called in prose (``"arena"``).
        task: The task the policies solve, and the goal of generalizing to unseen cases.
        quality: What the per-case quality number means.
        scale: Thresholds for reading quality.
        case_format: The exact text encoding of a case.
        constraints: Hard constraints, one sentence each (the loop rejects violations).
        advice: Soft guidance for designers (e.g. vary start and target across stages).
        example: One valid case text.
        texts: The domain's own words for prompt templates, by name. Presets use
            ``progression_key`` (what the lines of the progression plot are) and
            ``behaviour_key`` (the symbols of the behaviour image, as drawn) when present.
    """

    name: str
    case_key: str
    case_noun: str
    task: str
    quality: str
    scale: QualityScale
    case_format: str
    constraints: tuple[str, ...]
    advice: tuple[str, ...]
    example: str
    texts: Mapping[str, str] = field(default_factory=dict, hash=False, compare=False)


@runtime_checkable
class Domain(Protocol):
    """A problem whose cases a teacher writes as text. Cases are opaque objects to the loop."""

    name: str
    case_key: str

    def describe(self) -> DomainDescription:
        """Return the format, constraints, example and meaning of quality."""
        ...

    def parse_case(self, text: str, *, name: str) -> Any:
        """Read a case text; raise :class:`CaseError` listing every problem."""
        ...

    def case_text(self, case: Any) -> str:
        """Write a case back to its canonical text."""
        ...

    def repair_case(self, text: str, *, name: str) -> tuple[Any, tuple[str, ...]]:
        """Deterministic minimal repair: the nearest valid case and what changed.

        Raises:
            CaseError: if the text is too far from a case to repair.
        """
        ...

    def random_case(self, rng: np.random.Generator, *, name: str) -> Any:
        """Draw a fresh valid case."""
        ...

    def mutate_case(self, case: Any, rng: np.random.Generator, *, name: str) -> Any:
        """Return a valid small variation of ``case``."""
        ...

    def load_cases(self, spec: str) -> list[Any]:
        """Load a list of cases from a spec such as a file path or ``"builtin:NAME"``."""
        ...

    def render_cases(self, cases: Sequence[Any], *, titles: Sequence[str] | None = None) -> bytes:
        """Draw the cases as one PNG image."""
        ...


@runtime_checkable
class CaseGenerator(Protocol):
    """Optional domain capability: cases of named *kinds* at a chosen difficulty.

    Kinds are the domain's own labels (for navigation: ``"barrier"``, ``"u_trap"``, ``"maze"``,
    ...); adaptive teachers treat them as opaque strings. A domain that offers this also draws
    its *validation bag*: cases from its own generator and a seed of its own, never from the
    held-out test cases, which teachers may score policies on to see how they generalize.
    """

    def case_kinds(self) -> tuple[str, ...]:
        """The kinds :meth:`generate_case` accepts, in a stable order."""
        ...

    def generate_case(
        self, rng: np.random.Generator, *, name: str, kind: str, difficulty: float
    ) -> Any:
        """Draw a valid case of ``kind``; ``difficulty`` in ``[0, 1]`` (0 gentlest, 1 hardest)."""
        ...

    def validation_cases(self, *, seed: int, n: int) -> list[Any]:
        """``n`` cases spread over kinds and difficulties, drawn from ``seed`` alone."""
        ...

    def case_kind(self, case: Any) -> str | None:
        """The kind ``case`` was drawn as (one of :meth:`case_kinds`), or None if it has none
        (a case a teacher wrote, or one the domain cannot tell)."""
        ...

    def case_distance(self, a: Any, b: Any) -> float:
        """How different two cases are, from 0 (the same) to 1 (nothing in common)."""
        ...


@dataclass(frozen=True)
class ExpertCase:
    """One case of a domain's hand-designed curriculum.

    Attributes:
        case: The case.
        label: Its short name (``open_field``).
        reason: Why it comes where it does, in one or two sentences.
    """

    case: Any
    label: str
    reason: str


@runtime_checkable
class ExpertCurriculum(Protocol):
    """Optional domain capability: a hand-designed curriculum, served by the ``expert`` teacher.

    The teacher is generic; the cases, why each comes where it does, and the sentence that reads
    the feedback are the domain's.
    """

    def expert_curriculum(self) -> Sequence[ExpertCase]:
        """The curriculum's cases, in order."""
        ...

    def expert_understood(self, feedback: StageFeedback | None) -> str:
        """The expert teacher's reading of ``feedback`` (None before the first stage)."""
        ...
