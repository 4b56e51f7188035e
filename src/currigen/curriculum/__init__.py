"""The domain-agnostic curriculum loop (design §1).

A teacher proposes cases one at a time; after each stage an optimizer reports how its best
policy does on the accumulated bag, and the teacher answers with the next case. This package
holds the protocols that a domain, its optimizer and a teacher implement, the stage loop, the
run directory (transcript, stage folders, summary) and resume. It imports nothing from any
domain: navigation plugs in through :class:`DomainPlugin`.

Entry points:
    ``run_curriculum(config, out_dir, *, progress=None) -> RunSummary``
    ``resume_run(out_dir, *, progress=None) -> RunSummary``
    ``draw_missing_pictures(run_dir) -> {stage: {picture: path}}``
"""

from currigen.curriculum._accept import CurriculumStopped
from currigen.curriculum._config import (
    MAX_BATCH_EVALUATIONS,
    MAX_EVALUATIONS,
    MAX_SEED,
    MAX_STAGES,
    RunConfig,
    equal_episode_budget,
)
from currigen.curriculum._feedback import case_name
from currigen.curriculum._metrics import TestSetScore
from currigen.curriculum._pictures import draw_missing_pictures, stage_pictures
from currigen.curriculum._progress import NullProgress, ProgressSink
from currigen.curriculum._protocols import (
    Assessment,
    Assessor,
    CaseError,
    CaseGenerator,
    CaseInputError,
    CaseProbe,
    CaseProblem,
    CaseProposal,
    CaseRejection,
    CaseSetError,
    CaseSource,
    Domain,
    DomainDescription,
    DomainPlugin,
    DomainView,
    ExpertCase,
    ExpertCurriculum,
    Feedback,
    GenericView,
    GlossaryEntry,
    MessageKind,
    OnProgress,
    Optimizer,
    Picture,
    PluginFactory,
    ProbeResult,
    Progression,
    QualityScale,
    ReplyListener,
    SolutionView,
    SolvedRule,
    StageFeedback,
    StageOutcome,
    Teacher,
    TeacherContext,
    TeacherError,
    TeacherFactory,
    TeacherHistory,
    TeacherOptions,
    TranscriptEntry,
    TranscriptLog,
    Usage,
)
from currigen.curriculum._records import (
    RUN_FORMAT,
    CaseRecord,
    CaseScore,
    RunSummary,
    StageMetrics,
    StageRecord,
)
from currigen.curriculum._run_cases import (
    RUN_PREFIX,
    RunCase,
    RunCases,
    RunCasesError,
    read_run_cases,
    run_dir_of,
)
from currigen.curriculum._rundir import RunDirectory, RunDirectoryError
from currigen.curriculum._runner import resolve_plugin, resolve_teacher, resume_run, run_curriculum
from currigen.curriculum._seeding import stage_seed, teacher_rng, teacher_seed
from currigen.curriculum._test_sets import SEPARATOR as SET_SEPARATOR
from currigen.curriculum._test_sets import set_label, set_specs

__all__ = [
    "MAX_BATCH_EVALUATIONS",
    "MAX_EVALUATIONS",
    "MAX_SEED",
    "MAX_STAGES",
    "SET_SEPARATOR",
    "TestSetScore",
    "set_label",
    "set_specs",
    "RUN_PREFIX",
    "RunCase",
    "RunCases",
    "RunCasesError",
    "read_run_cases",
    "run_dir_of",
    "RUN_FORMAT",
    "CaseRecord",
    "CaseScore",
    "CurriculumStopped",
    "NullProgress",
    "ProgressSink",
    "RunConfig",
    "RunDirectory",
    "RunDirectoryError",
    "RunSummary",
    "StageMetrics",
    "StageRecord",
    "resolve_plugin",
    "resolve_teacher",
    "resume_run",
    "run_curriculum",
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
    "case_name",
    "draw_missing_pictures",
    "equal_episode_budget",
    "stage_pictures",
    "stage_seed",
    "teacher_rng",
    "teacher_seed",
]
