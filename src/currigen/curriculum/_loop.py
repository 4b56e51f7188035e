"""The stage loop of design §1, which also continues a run from its directory.

Stage k optimizes on the bag ``s0 .. s(k-1)``, warm-started from the state that stage k-1 saved.
After every stage but the last, the teacher gets the feedback and answers with the next case.
A straight run and a resumed one follow the same path: every warm start, feedback and teacher
answer is read back from the run directory, so a run killed at any point and resumed ends
identical to one that never stopped (for deterministic teachers and optimizers).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

from currigen.curriculum._accept import accept_proposal
from currigen.curriculum._config import RunConfig
from currigen.curriculum._feedback import build_feedback, case_name, feedback_text, response_text
from currigen.curriculum._pictures import (
    render_stage_pictures,
    size_limit,
    wanted_pictures,
    write_stage_pictures,
)
from currigen.curriculum._progress import NullProgress, ProgressSink
from currigen.curriculum._protocols import (
    CaseProposal,
    DomainPlugin,
    Teacher,
    TeacherContext,
    TeacherHistory,
    Usage,
)
from currigen.curriculum._records import (
    CaseRecord,
    CurriculumCase,
    RunSummary,
    StageImages,
    StageMetrics,
    StageRecord,
    UsageRecord,
)
from currigen.curriculum._rundir import (
    RunDirectory,
    atomic_write_bytes,
    atomic_write_json,
    read_record,
    read_records,
)
from currigen.curriculum._seeding import selection_seed, stage_seed
from currigen.curriculum._selection import BEST_VALIDATED, accepts_selection, selection_bag
from currigen.curriculum._transcript import Transcript
from currigen.curriculum._validation import (
    VALIDATION_JSON,
    VALIDATION_PNG,
    ValidationRecord,
    measure_validation,
    run_validation_bag,
    wants_validation,
)


class CurriculumLoop:
    """Runs (or continues) the run stored in ``run_dir`` with the given parts."""

    def __init__(
        self,
        *,
        config: RunConfig,
        run_dir: RunDirectory,
        plugin: DomainPlugin,
        teacher: Teacher,
        progress: ProgressSink | None = None,
    ):
        self.config, self.rd, self.plugin, self.teacher = config, run_dir, plugin, teacher
        self.progress: ProgressSink = progress or NullProgress()
        self.domain = plugin.domain
        self.transcript = Transcript(run_dir)
        self.context = TeacherContext(
            domain=self.domain,
            description=self.domain.describe(),
            n_stages=config.stages,
            feedback=config.feedback,
            administration=config.administration,
            transcript=self.transcript,
            replies=self.progress,
        )
        self.summary = RunSummary(status="running", config=config.to_json_dict())
        self._states: dict[int, Any] = {}
        # Drawn before any optimizer work, so a domain that cannot draw cases fails at once.
        self._validation: tuple[list[Any], list[str]] | None = None
        if wants_validation(config.feedback):
            self._validation = run_validation_bag(self.domain, config)
        self._selection = self._selection_bag()

    def _selection_bag(self) -> list[Any] | None:
        """The bag that chooses s_v, or None when the domain or the assessor cannot."""
        config = self.config
        bag = None
        if accepts_selection(self.plugin.assessor):
            exclude = self._validation[0] if self._validation else ()
            seed = selection_seed(config.seed)
            bag = selection_bag(self.domain, seed=seed, n=config.selection_size, exclude=exclude)
        if config.select == "validation" and not bag:
            raise ValueError(
                "select = 'validation' needs a domain that draws its own cases and an assessor "
                "that takes a selection bag; this run's cannot, so use select = 'train'"
            )
        return bag or None

    # public ---------------------------------------------------------------------------------
    def run(self) -> RunSummary:
        """Run every stage not yet committed; mark the summary failed if something raises."""
        self.summary = self.rd.read_summary() or self.summary
        if self.summary.status == "complete":
            return self.summary
        self.summary = self.summary.model_copy(update={"status": "running", "error": None})
        self.rd.write_summary(self.summary)
        self.progress.run_started(self.rd.root, self.config.stages, len(self.summary.stages) + 1)
        try:
            if self.config.administration == "batch":
                self._run_batch()
            else:
                self._run_progressive()
        except Exception as exc:
            self.summary = self.summary.model_copy(
                update={"status": "failed", "error": f"{type(exc).__name__}: {exc}"}
            )
            self.rd.write_summary(self.summary)
            raise
        self.summary = self.summary.model_copy(update={"status": "complete"}).with_totals()
        self.rd.write_summary(self.summary)
        self.progress.run_finished(self.summary)
        return self.summary

    # administration -------------------------------------------------------------------------
    def _run_progressive(self) -> None:
        n, committed = self.config.stages, len(self.summary.stages)
        known = [self._case_record(k) for k in range(1, committed + 1)]
        pending = self.rd.stage_dir(committed + 1) / "case.json"
        if committed < n and pending.exists():
            known.append(read_record(pending, CaseRecord))
        # Messages of an exchange that produced no committed case are asked again.
        entries = self.transcript.keep_only(lambda e: e.stage <= len(known) - 1)
        if known:
            feedbacks = tuple(
                self._feedback(self.summary.stages[i], known[: i + 1], probe=False)
                for i in range(len(known) - 1)
            )
            self.teacher.restore(
                TeacherHistory(
                    self.context, tuple(r.proposal() for r in known), feedbacks, tuple(entries)
                )
            )
        cases = [self.domain.parse_case(r.case, name=r.case_name) for r in known]
        for k in range(committed + 1, n + 1):
            if k > len(known):
                case, record = self._ask(k, known)
                known.append(record)
                cases.append(case)
            self._run_stage(k, cases, known, self.config.stage_budget())

    def _run_batch(self) -> None:
        if self.summary.stages:
            return
        path = self.rd.stage_dir(1) / "curriculum.json"
        if path.exists():
            known = read_records(path, CaseRecord)
        else:
            self.transcript.keep_only(lambda e: False)
            known, cases = [], []
            for i in range(1, self.config.stages + 1):
                case, record = self._ask(i, known, batch=True)
                known.append(record)
                cases.append(case)
            atomic_write_json(path, [r.model_dump(mode="json") for r in known])
            case_json = self.rd.stage_dir(1) / "case.json"
            atomic_write_json(case_json, known[-1].model_dump(mode="json"))
        cases = [self.domain.parse_case(r.case, name=r.case_name) for r in known]
        self._run_stage(1, cases, known, self.config.stage_budget())

    # teacher --------------------------------------------------------------------------------
    def _ask(self, k: int, known: list[CaseRecord], *, batch: bool = False) -> tuple[Any, Any]:
        """Get, check and record the case for stage (or batch position) ``k``."""
        started = time.perf_counter()
        logs = self.teacher.logs_transcript
        turn = 0 if batch else k - 1
        self.progress.teacher_asked(k)
        if k == 1:
            if not logs:
                d = self.context.description
                text = f"Design {self.config.stages} {d.case_noun}s, one at a time. {d.task}"
                self.transcript.append(stage=0, role="user", kind="context", text=text)
            proposal = self.teacher.first_case(self.context)
        elif batch:
            proposal = self.teacher.next_case(None)
        else:
            feedback = self._feedback(self.summary.stages[k - 2], known, probe=True)
            if not logs:
                self.transcript.append(
                    stage=turn, role="user", kind="feedback", text=feedback_text(feedback)
                )
            proposal = self.teacher.next_case(feedback)
        accepted = accept_proposal(
            proposal,
            stage=k,
            case_name=case_name(k - 1),
            teacher=self.teacher,
            domain=self.domain,
            config=self.config,
        )
        record = accepted.record.model_copy(
            update={"teacher_time_s": time.perf_counter() - started}
        )
        if not logs:
            shown = CaseProposal(
                record.proposed_case, record.understood, record.reasoning, record.teacher
            )
            text = response_text(shown, self.domain.case_key)
            self.transcript.append(stage=turn, role="assistant", kind="response", text=text)
        if not batch:
            atomic_write_json(self.rd.stage_dir(k) / "case.json", record.model_dump(mode="json"))
        self.progress.case_accepted(k, record.case_name, record.proposal(), record.source)
        return accepted.case, record

    def _feedback(self, record: StageRecord, known: Sequence[CaseRecord], *, probe: bool):
        state_probe = None
        if probe:
            state_probe = self.plugin.optimizer.probe(
                self._state(record.stage), top_k=self.config.top_k
            )
        return build_feedback(
            record,
            run_dir=self.rd,
            case_texts=[r.case for r in known[: len(record.metrics.train)]],
            n_stages=self.config.stages,
            feedback=self.config.feedback,
            probe=state_probe,
        )

    # optimizer ------------------------------------------------------------------------------
    def _state(self, stage: int) -> Any:
        if stage not in self._states:
            self._states = {stage: self.plugin.optimizer.load_state(self.rd.stage_dir(stage))}
        return self._states[stage]

    def _case_record(self, stage: int) -> CaseRecord:
        return read_record(self.rd.stage_dir(stage) / "case.json", CaseRecord)

    def _run_stage(self, k: int, cases: list, known: list[CaseRecord], budget: int) -> None:
        """Optimize stage ``k``, write its files, then commit it to the summary."""
        started = time.perf_counter()
        names = [r.case_name for r in known]
        self.progress.stage_started(k, names, budget)
        state, evaluations = self._optimize(k, cases, names, budget)
        metrics, images = self._write_stage_files(k, state, cases, names)
        validation = self._write_validation(k, state) if self._validation else None
        if validation is not None and "b" in self.config.feedback:
            images = images.model_copy(
                update={"validation": self.rd.relative(self.rd.stage_dir(k) / VALIDATION_PNG)}
            )
        record = self._stage_record(
            k, known, metrics, images, evaluations, time.perf_counter() - started
        ).model_copy(update={"validation": validation})
        self.summary = self.summary.model_copy(update={"stages": [*self.summary.stages, record]})
        self.rd.write_summary(self.summary)
        self.progress.stage_finished(record)

    def _optimize(self, k: int, cases: list, names: list[str], budget: int) -> tuple[Any, int]:
        """Run the optimizer, save its state and read it back; ``(state, evaluations)``."""
        opt, folder = self.plugin.optimizer, self.rd.stage_dir(k)
        outcome = opt.run_stage(
            cases,
            case_names=names,
            evaluations=budget,
            seed=stage_seed(self.config.seed, k),
            warm_start=self._state(k - 1) if k > 1 else None,
            on_progress=lambda e, q: self.progress.optimizer_progress(k, e, budget, q),
        )
        opt.save_state(outcome, folder)
        # Everything downstream reads the saved state, exactly as a resumed run would.
        self._states = {k: opt.load_state(folder)}
        return self._states[k], int(outcome.evaluations)

    def _write_validation(self, k: int, state: Any) -> ValidationRecord:
        """Modality ``v``: s* and the archive on the validation bag, and with ``b`` a picture."""
        cases, names = self._validation
        folder = self.rd.stage_dir(k)
        scale = self.context.description.scale
        record = measure_validation(self.plugin.optimizer, state, cases, names, scale)
        atomic_write_json(folder / VALIDATION_JSON, record.model_dump(mode="json"))
        if "b" in self.config.feedback:
            size = size_limit(self.config)
            png = self.plugin.optimizer.render_behaviour(state, cases, names, **size)
            atomic_write_bytes(folder / VALIDATION_PNG, png)
        return record

    def _write_stage_files(
        self, k: int, state: Any, cases: list, names: list[str]
    ) -> tuple[StageMetrics, StageImages]:
        """The stage's pictures, the held-out assessment and the run's best policy.

        With ``pictures="sent"`` only the pictures the teacher is sent are drawn here; the
        rest wait for :func:`draw_missing_pictures`, which draws the same bytes later.
        """
        folder = self.rd.stage_dir(k)
        wanted = wanted_pictures(self.config)
        drawn = render_stage_pictures(self.plugin, self.config, state, cases, names, wanted)
        # Like the size limit, ``picture=False`` is passed only when wanted, so assessors
        # written before the keyword keep working in runs that draw everything.
        extra: dict[str, Any] = {} if "test" in wanted else {"picture": False}
        if self._selection:  # likewise passed only to assessors that take it
            extra["selection"] = self._selection
        assessment = self.plugin.assessor.assess(state, cases, names, **extra)
        drawn["test"] = assessment.test_png
        written = write_stage_pictures(folder, drawn)
        atomic_write_json(folder / "metrics.json", assessment.metrics.model_dump(mode="json"))
        self._save_policies(state, assessment.selected)
        paths = {key: self.rd.relative(path) for key, path in written.items()}
        return assessment.metrics, StageImages(**paths)

    def _save_policies(self, state: Any, selected: Any) -> None:
        """``best.json`` (s*, or s_v with ``select = "validation"``) and ``best_validated.json``."""
        opt = self.plugin.optimizer
        if selected is None:
            opt.save_best(state, self.rd.best_path)
            return
        opt.save_best(state, self.rd.root / BEST_VALIDATED, elite=selected)
        if self.config.select == "validation":
            opt.save_best(state, self.rd.best_path, elite=selected)
        else:
            opt.save_best(state, self.rd.best_path)

    def _stage_record(
        self,
        k: int,
        known: list[CaseRecord],
        metrics: StageMetrics,
        images: StageImages,
        evaluations: int,
        wall_time_s: float,
    ) -> StageRecord:
        """The summary entry of stage ``k``: its newest case (or batch curriculum) and results."""
        newest = known[-1]
        batch = self.config.administration == "batch"
        usage = sum((r.usage.to_usage() for r in known), start=Usage())
        curriculum = [
            CurriculumCase(
                case_name=r.case_name,
                case=r.case,
                understood=r.understood,
                reasoning=r.reasoning,
                source=r.source,
            )
            for r in known
        ]
        return StageRecord(
            stage=k,
            case_name=newest.case_name,
            case=newest.case,
            understood=newest.understood,
            reasoning=newest.reasoning,
            source=newest.source,
            metrics=metrics,
            evaluations=evaluations,
            wall_time_s=wall_time_s,
            teacher_time_s=sum(r.teacher_time_s for r in known) if batch else newest.teacher_time_s,
            usage=UsageRecord.of(usage) if batch else newest.usage,
            images=images,
            curriculum=curriculum if batch else None,
        )
