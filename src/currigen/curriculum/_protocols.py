"""The contracts between the stage loop, a problem domain, its optimizer and a teacher.

The loop (design §1) knows nothing about any problem. A *domain* plug-in tells it how to read,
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

from currigen._usage import Usage
from currigen.curriculum._cases import (
    CaseError,
    CaseGenerator,
    CaseInputError,
    CaseProblem,
    CaseSetError,
    Domain,
    DomainDescription,
    ExpertCase,
    ExpertCurriculum,
    QualityScale,
)
from currigen.curriculum._optimizing import (
    Assessment,
    Assessor,
    CaseProbe,
    DomainPlugin,
    OnProgress,
    Optimizer,
    PluginFactory,
    ProbeResult,
    Progression,
    StageOutcome,
)
from currigen.curriculum._validation import ValidationRecord
from currigen.curriculum._view import (
    DomainView,
    GenericView,
    GlossaryEntry,
    Picture,
    SolutionView,
    SolvedRule,
)

__all__ = [
    "Assessment",
    "Assessor",
    "CaseError",
    "CaseGenerator",
    "CaseInputError",
    "CaseProbe",
    "CaseProblem",
    "CaseProposal",
    "CaseRejection",
    "CaseSetError",
    "CaseSource",
    "Domain",
    "DomainDescription",
    "DomainPlugin",
    "DomainView",
    "ExpertCase",
    "ExpertCurriculum",
    "Feedback",
    "GenericView",
    "GlossaryEntry",
    "MessageKind",
    "OnProgress",
    "Optimizer",
    "Picture",
    "PluginFactory",
    "ProbeResult",
    "Progression",
    "QualityScale",
    "ReplyListener",
    "Role",
    "SolutionView",
    "SolvedRule",
    "StageFeedback",
    "StageOutcome",
    "Teacher",
    "TeacherContext",
    "TeacherError",
    "TeacherFactory",
    "TeacherHistory",
    "TeacherOptions",
    "TranscriptEntry",
    "TranscriptLog",
    "Usage",
]

Feedback = Literal["n", "np", "npb", "nv", "npv", "npbv"]
"""Feedback modality letters: numbers (n), progression plot (p), behaviour picture (b), and the
validation signal (v: s* and the archive on unseen cases of the domain's own drawing)."""

FEEDBACK_MODALITIES: tuple[str, ...] = ("n", "np", "npb", "nv", "npv", "npbv")
FEEDBACK_HELP = (
    "n numeric, np + progression plot, npb + behaviour image; a trailing v (nv, npv, npbv) "
    "adds s* and the archive on a validation bag of unseen cases (never the test cases)."
)
"""Feedback modality: numeric, numeric + progression plot, numeric + progression + behaviour."""

Role = Literal["system", "user", "assistant"]
MessageKind = Literal["context", "feedback", "repair", "response", "static"]
CaseSource = Literal["teacher", "repaired", "fallback"]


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
        notes: The teacher's own JSON-ready record of how it chose (e.g. the hybrid teacher's
            screen numbers); stored in ``case.json`` and given back on resume.
    """

    case_text: str
    understood: str
    reasoning: str
    source: str
    attempts: int = 1
    raw: str | None = None
    problems: tuple[CaseProblem, ...] = ()
    usage: Usage = Usage()
    notes: Mapping[str, Any] = field(default_factory=dict, compare=False)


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
        thinking: str | None = None,
    ) -> None:
        """Record one message; ``stage`` is the last completed stage (0 before the first).

        ``thinking`` is the model's extended-thinking text of an answer, if it sent one.
        """
        ...


@dataclass(frozen=True)
class TeacherOptions:
    """What a teacher factory gets from the run configuration.

    Attributes:
        feedback: The feedback modality of the run.
        n_stages: Number of cases the curriculum needs.
        seed: The teacher's own seed (derived from the run seed).
        run_dir: The run directory (e.g. for a manual teacher's prompt files), or None.
        teacher_options: The teacher's own options (``RunConfig.teacher_options``), opaque to
            the loop. ``make_teacher`` validates a mapping with the options model the
            teacher's registration declares, so the factory gets an instance of that model.
    """

    feedback: Feedback | None
    n_stages: int
    seed: int
    run_dir: Path | None = None
    teacher_options: Any = field(default_factory=dict)


class ReplyListener(Protocol):
    """Hears about every reply a teacher's model gives (the CLI shows tokens, cost, latency)."""

    def teacher_replied(self, stage: int, usage: Usage, latency_s: float) -> None:
        """One reply for stage ``stage`` arrived, after ``latency_s`` seconds (retries in)."""
        ...


class _NoListener:
    def teacher_replied(self, stage: int, usage: Usage, latency_s: float) -> None:
        pass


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
        replies: Told of every model reply (teachers that talk to a model call it).
    """

    domain: Domain
    description: DomainDescription
    n_stages: int
    feedback: Feedback | None
    administration: Literal["progressive", "batch"]
    transcript: TranscriptLog
    replies: ReplyListener = field(default_factory=_NoListener, compare=False, repr=False)


@dataclass(frozen=True)
class StageFeedback:
    """What the optimizer reports to the teacher after stage ``stage`` (only training cases).

    Attributes:
        stage: The stage just finished (1-based).
        n_stages: Total stages.
        feedback: The run's modality (None for teachers that read none); the teacher decides
            what to send accordingly.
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
        validation: s* and the archive on the run's validation bag (modality ``v``), or None.
        validation_png: s*'s behaviour on the validation bag (modality ``v`` with ``b``).
    """

    stage: int
    n_stages: int
    feedback: Feedback | None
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
    validation: ValidationRecord | None = None
    validation_png: bytes | None = field(default=None, repr=False)

    def images(self) -> tuple[bytes, ...]:
        """The images the modality sends, in order: the plot (p), the behaviour picture (b),
        and with ``v`` and ``b`` the behaviour on the validation bag (none without a modality)."""
        wanted, feedback = [], self.feedback or ""
        if "p" in feedback:
            wanted.append(self.progression_png)
        if "b" in feedback:
            wanted.append(self.behaviour_png)
            if "v" in feedback:
                wanted.append(self.validation_png)
        return tuple(png for png in wanted if png is not None)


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
    thinking: str | None = None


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
