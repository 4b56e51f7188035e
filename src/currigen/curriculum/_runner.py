"""Public entry points: start a run, continue one.

The domain and the teacher are looked up by the names in the configuration when a run starts,
through ``importlib`` (like entry points), so this package holds no import of any domain or
teacher module; callers and tests may also pass the parts directly.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from currigen.curriculum._config import RunConfig
from currigen.curriculum._loop import CurriculumLoop
from currigen.curriculum._progress import ProgressSink
from currigen.curriculum._protocols import DomainPlugin, Teacher, TeacherError, TeacherOptions
from currigen.curriculum._records import RunSummary
from currigen.curriculum._reselect import Select, change_selection
from currigen.curriculum._rundir import RunDirectory, RunDirectoryError
from currigen.curriculum._seeding import teacher_seed

# Where plug-ins and teachers are found by name; resolved only when a run needs them.
_DOMAINS_MODULE = "currigen.domains"
_TEACHERS_MODULE = "currigen.teachers"


def resolve_plugin(config: RunConfig) -> DomainPlugin:
    """The domain plug-in that ``config.domain`` names, with its held-out cases loaded."""
    domains = importlib.import_module(_DOMAINS_MODULE)
    return domains.make_plugin(config.domain, config.test_cases, config.optimizer)


def resolve_teacher(config: RunConfig, run_dir: Path | None = None) -> Teacher:
    """The teacher that ``config.teacher`` names."""
    teachers = importlib.import_module(_TEACHERS_MODULE)
    options = TeacherOptions(
        feedback=config.feedback,
        n_stages=config.stages,
        seed=teacher_seed(config.seed),
        run_dir=run_dir,
        teacher_options=config.teacher_options,
    )
    teacher = teachers.make_teacher(config.teacher, options)
    if config.administration == "batch" and getattr(teacher, "needs_feedback", False):
        raise RunDirectoryError(
            f"the {config.teacher!r} teacher adapts to stage feedback, so it cannot give a batch "
            "curriculum; use expert, random, file:PATH, llm-static or replay:DIR"
        )
    return teacher


def truthful_config(config: RunConfig) -> RunConfig:
    """``config`` as it is recorded: no feedback modality for a teacher that reads none.

    Offline teachers (procedural, expert, random, file) are sent no plots or images,
    so their runs must not claim a modality; their results do not depend on it. A teacher
    name the registry does not know (a test's own object, say) keeps the configuration as given.
    """
    if config.feedback is None:
        return config
    teachers = importlib.import_module(_TEACHERS_MODULE)
    name, _ = teachers.split_spec(config.teacher)
    plugin = teachers.teacher_plugin(name)
    if plugin is None or plugin.feedback_modality:
        return config
    return config.model_copy(update={"feedback": None})


def _loop(
    config: RunConfig,
    run_dir: RunDirectory,
    plugin: DomainPlugin,
    teacher: Teacher,
    progress: ProgressSink | None,
) -> CurriculumLoop:
    # Both callers resolve the plug-in and the teacher first, each with its own error wording.
    return CurriculumLoop(
        config=config, run_dir=run_dir, plugin=plugin, teacher=teacher, progress=progress
    )


def run_curriculum(
    config: RunConfig,
    out_dir: Path,
    *,
    progress: ProgressSink | None = None,
    plugin: DomainPlugin | None = None,
    teacher: Teacher | None = None,
    estimate: Mapping[str, Any] | None = None,
) -> RunSummary:
    """Run a curriculum into ``out_dir`` and return its summary.

    If ``out_dir`` already holds this same configuration, the run continues where it stopped
    (a complete run is returned untouched).

    Args:
        config: The run configuration.
        out_dir: Run directory; created if missing, refused if it holds another run.
        progress: Optional sink for live progress.
        plugin: The domain parts; default: the plug-in named by ``config.domain``.
        teacher: A ready teacher; default: the one named by ``config.teacher``.
        estimate: The cost estimate made before the run (``currigen.estimate``), recorded in
            ``summary.json`` beside the actual usage.

    Raises:
        RunDirectoryError: ``out_dir`` holds something else.
    """
    config = truthful_config(config)
    run_dir = RunDirectory(Path(out_dir))
    if run_dir.check(config):
        summary = run_dir.read_summary()
        if summary is not None and summary.status == "complete":
            return summary
    # Build the parts first: a teacher or plug-in that cannot start leaves no directory behind.
    plugin = plugin or resolve_plugin(config)
    teacher = teacher or resolve_teacher(config, run_dir.root)
    run_dir.prepare(config)
    run_dir.remove_stale_temporaries()  # of a run killed while writing
    loop = _loop(config, run_dir, plugin, teacher, progress)
    if estimate is not None:
        loop.summary = loop.summary.model_copy(update={"estimate": dict(estimate)})
    return loop.run()


def resume_run(
    out_dir: Path,
    *,
    progress: ProgressSink | None = None,
    plugin: DomainPlugin | None = None,
    teacher: Teacher | None = None,
    select: Select | None = None,
) -> RunSummary:
    """Continue the run in ``out_dir`` after its last completed stage.

    Recorded teacher answers are reused, never asked again. Resuming a complete run returns
    its summary and changes nothing, except that ``select`` (which policy ``best.json``
    holds; None keeps the recorded choice) is applied to it at once.
    """
    run_dir = RunDirectory(Path(out_dir))
    if select is not None:
        change_selection(run_dir, select)
    config = run_dir.load_config()
    summary = run_dir.read_summary()
    if summary is not None and summary.status == "complete":
        return summary
    try:
        plugin = plugin or resolve_plugin(config)
        teacher = teacher or resolve_teacher(config, run_dir.root)
    except TeacherError as exc:
        # The teacher comes from config.json here, so name the file the user has to look at.
        raise RunDirectoryError(
            f"{run_dir.config_path}: the run's teacher cannot start: {exc}"
        ) from None
    run_dir.remove_stale_temporaries()  # of a run killed while writing
    return _loop(config, run_dir, plugin, teacher, progress).run()
