"""The contracts between the stage loop, a problem domain, its optimizer and a teacher.

The loop (SPEC §1) knows nothing about any problem. A *domain* plug-in tells it how to read,
write, check, repair, generate and draw *cases*; an *optimizer* runs one stage on a bag of cases;
an *assessor* measures generalization on held-out cases that nobody else ever sees; a *teacher*
proposes the next case from the feedback.

Case objects are opaque to the loop (``object``): only the domain looks inside them. Everything
that crosses to a teacher is plain text, numbers and PNG bytes.

Response-parsing contract (for teachers that read free text, such as an LLM):
    A response is a JSON object with the keys ``domain.case_key`` (for navigation ``"grid"``),
    ``"understood"`` and ``"reasoning"``. The teacher turns it into a :class:`CaseProposal`:
    ``case_text`` is the string under the case key (a list of rows may be joined by the parser as
    the domain's format says), ``raw`` is the whole response text, and ``problems`` lists what
    could not be read (no JSON object, missing key, ...). A proposal with problems, or whose case
    the domain rejects, goes back to the teacher through :meth:`Teacher.revise` (up to the run's
    ``repair_tries``); after that the loop falls back to the domain's deterministic repair or
    stops, as the run configuration says. Teachers never validate against test cases; they never
    get them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol, runtime_checkable

import numpy as np

Feedback = Literal["n", "np", "npb"]
"""Feedback modality: numeric, numeric + progression plot, numeric + progression + behaviour."""

Role = Literal["system", "user", "assistant"]
MessageKind = Literal["context", "feedback", "repair", "response", "static"]
CaseSource = Literal["teacher", "repaired", "fallback"]


# --------------------------------------------------------------------------------------------
# Cases and their problems
# --------------------------------------------------------------------------------------------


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


class CaseError(ValueError):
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


# --------------------------------------------------------------------------------------------
# Optimizer side
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Progression:
    """Quality of the best-so-far policy over one stage.

    Attributes:
        evaluations: ``(I,)`` evaluations spent after each iteration.
        quality: ``(I, C)`` per-case quality of the best-so-far policy.
        fitness: ``(I, C)`` per-case fitness of the best-so-far policy.
    """

    evaluations: np.ndarray
    quality: np.ndarray
    fitness: np.ndarray


@dataclass(frozen=True)
class StageOutcome:
    """What an optimizer stage produced, in domain-free numbers.

    Attributes:
        quality: ``(C,)`` quality of the stage's best policy on each case of the bag.
        fitness: ``(C,)`` fitness of the best policy on each case.
        best_fitness: Fitness of the best policy on the whole bag (what the optimizer minimized).
        evaluations: Fitness evaluations spent.
        wall_time_s: Seconds spent optimizing.
        progression: The per-iteration record.
        reached: ``(C,)`` whether the policy solved each case (domain's own notion).
        state: Opaque optimizer result; only the optimizer reads it.
    """

    quality: tuple[float, ...]
    fitness: tuple[float, ...]
    best_fitness: float
    evaluations: int
    wall_time_s: float
    progression: Progression
    reached: tuple[bool, ...]
    state: Any = field(repr=False, default=None)


@dataclass(frozen=True)
class ProbeResult:
    """Quality of the current policies on candidate cases (lower is better).

    Attributes:
        best: ``(n,)`` quality of the best policy (s*) on each candidate.
        elites: ``(k, n)`` quality of the top-k elites (best first) on each candidate.
    """

    best: np.ndarray
    elites: np.ndarray


CaseProbe = Callable[[Sequence[Any]], ProbeResult]
"""Scores candidate cases with the current policies; given to teachers with the feedback."""

OnProgress = Callable[[int, Sequence[float]], None]
"""Called by an optimizer as ``on_progress(evaluations_so_far, per_case_quality)``."""


@dataclass(frozen=True)
class Assessment:
    """Held-out measurements of one stage's results (never shown to a teacher).

    Attributes:
        metrics: JSON-ready mapping with ``f_train``, ``f_test``, ``archive_best_test``,
            ``quality_mean``, ``train`` and ``test`` (see docs/architecture.md).
        test_png: The best policy's behaviour on the held-out cases, or None.
    """

    metrics: Mapping[str, Any]
    test_png: bytes | None


@runtime_checkable
class Optimizer(Protocol):
    """Runs stages on accumulating bags, warm-started from the previous stage's saved state."""

    def run_stage(
        self,
        cases: Sequence[Any],
        *,
        evaluations: int,
        seed: int,
        warm_start: Any | None,
        on_progress: OnProgress | None = None,
    ) -> StageOutcome:
        """Optimize on ``cases``; ``warm_start`` is a state from :meth:`load_state`, or None."""
        ...

    def save_state(self, outcome: StageOutcome, folder: Path) -> None:
        """Write everything needed to warm-start and to report (archive, best, progression)."""
        ...

    def load_state(self, folder: Path) -> Any:
        """Read back what :meth:`save_state` wrote; the loop warm-starts only from this."""
        ...

    def best_json(self, state: Any) -> Mapping[str, Any]:
        """The stage's best policy as a JSON-ready mapping (the run's ``best.json``)."""
        ...

    def render_progression(self, state: Any, case_names: Sequence[str]) -> bytes:
        """PNG: quality against evaluations, one line per case, legend ``case_names``."""
        ...

    def render_behaviour(
        self, state: Any, cases: Sequence[Any], case_names: Sequence[str]
    ) -> bytes:
        """PNG: the best policy's behaviour on every training case."""
        ...

    def probe(self, state: Any, *, top_k: int = 8) -> CaseProbe:
        """A scorer of candidate cases by the best policy and the top-k elites of ``state``."""
        ...


@runtime_checkable
class Assessor(Protocol):
    """Measures generalization on held-out cases that it alone holds."""

    def assess(self, state: Any, cases: Sequence[Any], case_names: Sequence[str]) -> Assessment:
        """Score the stage's best policy and archive on the training bag and the held-out set."""
        ...


@dataclass(frozen=True)
class DomainPlugin:
    """The parts a domain contributes to a run."""

    domain: Domain
    optimizer: Optimizer
    assessor: Assessor


PluginFactory = Callable[[str, Mapping[str, Any]], DomainPlugin]
"""``factory(test_cases_spec, optimizer_options) -> DomainPlugin``."""


# --------------------------------------------------------------------------------------------
# Teacher side
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Usage:
    """Tokens and money a teacher spent (zeros for offline teachers)."""

    input_tokens: int = 0
    output_tokens: int = 0
    cost_usd: float | None = None

    def __add__(self, other: Usage) -> Usage:
        cost = None
        if self.cost_usd is not None or other.cost_usd is not None:
            cost = (self.cost_usd or 0.0) + (other.cost_usd or 0.0)
        return Usage(
            self.input_tokens + other.input_tokens, self.output_tokens + other.output_tokens, cost
        )


@dataclass(frozen=True)
class CaseProposal:
    """A teacher's answer: the next case and why.

    Attributes:
        case_text: The case in the domain's text format ("" if none could be read).
        understood: One sentence: the teacher's reading of the feedback.
        reasoning: Why this case is the right next step.
        source: Who wrote it, e.g. ``"llm"``, ``"procedural"``, ``"expert"``.
        attempts: How many requests it took (1 = first try).
        raw: The raw response text, if any.
        problems: Problems found while reading the response (empty if it was well formed).
        usage: Tokens and cost of producing it.
    """

    case_text: str
    understood: str
    reasoning: str
    source: str
    attempts: int = 1
    raw: str | None = None
    problems: tuple[CaseProblem, ...] = ()
    usage: Usage = Usage()


class TranscriptLog(Protocol):
    """Where a teacher records the conversation (the run's ``transcript.jsonl``)."""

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
    ) -> None:
        """Record one message; ``stage`` is the last completed stage (0 before the first)."""
        ...


@dataclass(frozen=True)
class TeacherOptions:
    """What a teacher factory gets from the run configuration.

    Attributes:
        feedback: The feedback modality of the run.
        n_stages: Number of cases the curriculum needs.
        seed: The teacher's own seed (derived from the run seed).
        provider: Provider settings for LLM teachers, opaque to the loop (None offline).
        run_dir: The run directory (e.g. for a manual teacher's prompt files), or None.
    """

    feedback: Feedback
    n_stages: int
    seed: int
    provider: Mapping[str, Any] | None = None
    run_dir: Path | None = None


@dataclass(frozen=True)
class TeacherContext:
    """Everything a teacher may know when asked for the first case.

    Attributes:
        domain: The domain (case format, generators); it holds no held-out cases.
        description: ``domain.describe()``, for prompt templates.
        n_stages: Number of stages (and of cases) in the run.
        feedback: The feedback modality.
        administration: ``"progressive"`` (feedback after each stage) or ``"batch"`` (none).
        transcript: Where to record messages (teachers with ``logs_transcript``).
    """

    domain: Domain
    description: DomainDescription
    n_stages: int
    feedback: Feedback
    administration: Literal["progressive", "batch"]
    transcript: TranscriptLog


@dataclass(frozen=True)
class StageFeedback:
    """What the optimizer reports to the teacher after stage ``stage`` (only training cases).

    Attributes:
        stage: The stage just finished (1-based).
        n_stages: Total stages.
        feedback: The run's modality; the teacher decides what to send accordingly.
        case_names: ``s0, s1, ...``, one per case in the bag.
        case_texts: The bag's cases as text.
        quality: Per-case quality of the best policy (final distance for navigation).
        fitness: Per-case fitness of the best policy.
        best_fitness: Fitness on the whole bag.
        quality_mean: Mean quality over the bag.
        newest_quality: Quality on the newest case.
        progression_png: Quality-against-evaluations plot.
        behaviour_png: The best policy's behaviour on every training case.
        probe: Scores candidate cases with the current policies (for adaptive teachers).
    """

    stage: int
    n_stages: int
    feedback: Feedback
    case_names: tuple[str, ...]
    case_texts: tuple[str, ...]
    quality: tuple[float, ...]
    fitness: tuple[float, ...]
    best_fitness: float
    quality_mean: float
    newest_quality: float
    progression_png: bytes | None = field(default=None, repr=False)
    behaviour_png: bytes | None = field(default=None, repr=False)
    probe: CaseProbe | None = field(default=None, repr=False, compare=False)


@dataclass(frozen=True)
class CaseRejection:
    """Why the loop refused a proposal; sent back to the teacher through ``revise``."""

    stage: int
    proposal: CaseProposal
    problems: tuple[CaseProblem, ...]
    attempt: int
    tries_left: int


@dataclass(frozen=True)
class TranscriptEntry:
    """One recorded message, as read back from ``transcript.jsonl``."""

    seq: int
    stage: int
    role: Role
    kind: MessageKind
    text: str
    images: tuple[str, ...]
    usage: Usage | None
    attempt: int
    time: float


@dataclass(frozen=True)
class TeacherHistory:
    """What a resumed teacher gets: the proposals it made and the conversation so far.

    ``proposals[i]`` is the accepted proposal for stage ``i + 1``; ``feedbacks[i]`` is the
    feedback after stage ``i + 1`` that preceded ``proposals[i + 1]`` (without ``probe``).
    """

    context: TeacherContext
    proposals: tuple[CaseProposal, ...]
    feedbacks: tuple[StageFeedback, ...]
    transcript: tuple[TranscriptEntry, ...]


@runtime_checkable
class Teacher(Protocol):
    """A curriculum designer.

    Class attributes:
        name: Short name, e.g. ``"procedural"``.
        needs_feedback: True if it cannot work without stage feedback (so not in batch mode).
        logs_transcript: True if it records its own messages in the transcript; otherwise the
            loop records a plain summary of the feedback and the proposal.

    The loop calls ``first_case`` once, then ``next_case`` after every stage but the last
    (with ``None`` in batch administration), and ``revise`` when a proposal is rejected.
    On resume it calls ``restore`` instead of repeating the calls already answered.
    """

    name: str
    needs_feedback: bool
    logs_transcript: bool

    def first_case(self, context: TeacherContext) -> CaseProposal: ...

    def next_case(self, feedback: StageFeedback | None) -> CaseProposal: ...

    def revise(self, rejection: CaseRejection) -> CaseProposal | None:
        """Return a corrected proposal, or None if this teacher cannot revise."""
        ...

    def restore(self, history: TeacherHistory) -> None:
        """Reach the state of a teacher that already made ``history.proposals``."""
        ...


TeacherFactory = Callable[[str | None, TeacherOptions], Teacher]
"""``factory(argument, options)``; ``argument`` is what follows ``name:`` in a spec."""


class TeacherError(RuntimeError):
    """A teacher could not be built or could not answer; the message says what to do."""
