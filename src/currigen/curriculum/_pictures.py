"""Which stage pictures a run draws as it goes, and drawing the rest later from saved states.

Every stage can have three pictures: the progression plot and the behaviour sheet (what a
teacher with modality ``p`` or ``b`` is sent) and the test sheet (for people only). A run with
``pictures="all"`` draws all three after every stage, for its report. A run with
``pictures="sent"`` (what campaigns use) draws only what its teacher is sent, and
:func:`draw_missing_pictures` draws the others when someone first wants them. It reads the same
saved state, cases and names the loop had, so it writes the same bytes the run would have.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from pathlib import Path
from typing import Any

from currigen._atomic import atomic_write_bytes
from currigen.curriculum._config import RunConfig
from currigen.curriculum._protocols import DomainPlugin
from currigen.curriculum._records import StageRecord
from currigen.curriculum._rundir import RunDirectory

PROGRESSION_PNG = "progression.png"
BEHAVIOUR_PNG = "behaviour.png"
TEST_PNG = "test.png"

#: Picture key (a ``StageImages`` field) to its file in the stage folder.
STAGE_PICTURES: dict[str, str] = {
    "progression": PROGRESSION_PNG,
    "behaviour": BEHAVIOUR_PNG,
    "test": TEST_PNG,
}


def wanted_pictures(config: RunConfig) -> frozenset[str]:
    """The picture keys a stage of ``config`` draws while the run goes."""
    if config.pictures == "all":
        return frozenset(STAGE_PICTURES)
    sent = config.feedback or ""
    return frozenset(
        key for key, letter in (("progression", "p"), ("behaviour", "b")) if letter in sent
    )


def size_limit(config: RunConfig) -> dict[str, int]:
    """The ``max_side_px`` keyword of the render calls, passed only when the run sets one (so
    optimizers without it keep working)."""
    return {} if config.image_size is None else {"max_side_px": config.image_size}


def render_stage_pictures(
    plugin: DomainPlugin,
    config: RunConfig,
    state: Any,
    cases: Sequence[Any],
    names: Sequence[str],
    keys: Collection[str],
) -> dict[str, bytes | None]:
    """The optimizer's pictures among ``keys`` (progression, behaviour) of one stage's state.
    The test sheet comes from the assessor, with its numbers."""
    opt, size = plugin.optimizer, size_limit(config)
    drawn: dict[str, bytes | None] = {}
    if "progression" in keys:
        drawn["progression"] = opt.render_progression(state, names, **size)
    if "behaviour" in keys:
        drawn["behaviour"] = opt.render_behaviour(state, cases, names, **size)
    return drawn


def write_stage_pictures(folder: Path, pictures: dict[str, bytes | None]) -> dict[str, Path]:
    """Write each picture to its file in the stage folder; return the paths by key."""
    written: dict[str, Path] = {}
    for key, png in pictures.items():
        if png is not None:
            written[key] = folder / STAGE_PICTURES[key]
            atomic_write_bytes(written[key], png)
    return written


def stage_pictures(run_dir: RunDirectory, record: StageRecord) -> dict[str, Path]:
    """The pictures stage ``record`` has on disk, recorded or drawn later, by key."""
    recorded = record.images.model_dump()
    found: dict[str, Path] = {}
    for key, filename in STAGE_PICTURES.items():
        path = (
            run_dir.root / recorded[key]
            if recorded.get(key)
            else run_dir.stage_dir(record.stage) / filename
        )
        if path.is_file():
            found[key] = path
    return found


def draw_missing_pictures(
    run_dir: str | Path,
    *,
    stages: Collection[int] | None = None,
    plugin: DomainPlugin | None = None,
) -> dict[int, dict[str, Path]]:
    """Draw every picture a committed stage of the run lacks; return all of them by stage.

    A stage that has every picture is not touched, so a second call does nothing. The summary
    is not rewritten (a run may still be writing it): :func:`stage_pictures` finds the new
    files in the stage folders.

    Args:
        run_dir: A run directory.
        stages: Only these stages (numbers); None for all.
        plugin: The domain parts; default: the plug-in that the run's configuration names.
    """
    rd = RunDirectory(Path(run_dir))
    summary = rd.read_summary()
    if summary is None:
        return {}
    config: RunConfig | None = None  # read only if something is missing
    found: dict[int, dict[str, Path]] = {}
    for record in summary.stages:
        if stages is not None and record.stage not in stages:
            continue
        have = stage_pictures(rd, record)
        # A run without test cases has no test sheet to draw.
        drawable = [k for k in STAGE_PICTURES if k != "test" or record.metrics.f_test is not None]
        missing = [key for key in drawable if key not in have]
        if missing:
            config = config or rd.load_config()
            if plugin is None:
                from currigen.curriculum._runner import resolve_plugin

                plugin = resolve_plugin(config)
            have.update(_draw(rd, config, plugin, record, summary.stages, missing))
        found[record.stage] = have
    return found


def _draw(
    rd: RunDirectory,
    config: RunConfig,
    plugin: DomainPlugin,
    record: StageRecord,
    stages: Sequence[StageRecord],
    missing: Sequence[str],
) -> dict[str, Path]:
    """Draw the ``missing`` pictures of one stage exactly as the loop would have."""
    folder = rd.stage_dir(record.stage)
    state = plugin.optimizer.load_state(folder)
    cases, names = _stage_cases(plugin, record, stages)
    drawn = render_stage_pictures(plugin, config, state, cases, names, missing)
    if "test" in missing:
        drawn["test"] = plugin.assessor.assess(state, cases, names).test_png
    return write_stage_pictures(folder, drawn)


def _stage_cases(
    plugin: DomainPlugin, record: StageRecord, stages: Sequence[StageRecord]
) -> tuple[list[Any], list[str]]:
    """The bag stage ``record`` trained on, parsed, and its case names."""
    if record.curriculum is not None:  # batch administration: the whole curriculum at once
        pairs = [(c.case_name, c.case) for c in record.curriculum]
    else:
        pairs = [(s.case_name, s.case) for s in stages[: record.stage]]
    cases = [plugin.domain.parse_case(text, name=name) for name, text in pairs]
    return cases, [name for name, _ in pairs]
