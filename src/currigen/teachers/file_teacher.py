"""The file teacher: a fixed curriculum read from a case file, served in order.

The file is read by the domain (for navigation, an arena file: one ``name grid`` per line), so
the teacher works for any domain. It must hold at least as many cases as the run has stages.
``file:builtin:NAME`` serves a set the domain ships (for navigation ``builtin:expert`` or the
authors' ``builtin:jgea-train``). A domain may name specs that no teacher may serve (its test
sets) with an optional ``held_out_reason(spec)`` method; the teacher refuses them.
"""

from __future__ import annotations

from pathlib import Path

from currigen.curriculum import (
    RUN_PREFIX,
    CaseProposal,
    TeacherContext,
    TeacherError,
    TeacherOptions,
    run_dir_of,
)
from currigen.teachers._base import TeacherBase

BUILTIN_PREFIX = "builtin:"
"""A case spec the domain resolves to a set it ships, not a path."""


class FileTeacher(TeacherBase):
    """Serves the cases of ``path`` one per stage."""

    name = "file"

    def __init__(self, path: Path, *, seed: int = 0):
        super().__init__(seed=seed)
        self.path = Path(path)
        self._cases: list | None = None

    def _load(self, context: TeacherContext) -> list:
        if self._cases is None:
            held_out = getattr(context.domain, "held_out_reason", None)
            reason = held_out(str(self.path)) if held_out is not None else None
            if reason:
                raise TeacherError(f"file teacher: cannot serve {self.path}: {reason}")
            try:
                cases = context.domain.load_cases(str(self.path))
            except (OSError, ValueError) as exc:
                raise TeacherError(f"file teacher: cannot read {self.path}: {exc}") from exc
            if len(cases) < context.n_stages:
                raise TeacherError(
                    f"file teacher: {self.path} holds {len(cases)} cases but the run has "
                    f"{context.n_stages} stages; add cases or run with --stages {len(cases)}"
                )
            self._cases = cases
        return self._cases

    def _propose(self, stage: int) -> CaseProposal:
        assert self.context is not None
        cases = self._load(self.context)
        case = cases[stage - 1]
        label = getattr(case, "name", "") or f"#{stage}"
        return CaseProposal(
            case_text=self.context.domain.case_text(case),
            understood="A fixed curriculum does not read the feedback.",
            reasoning=f"Case {stage} of the fixed curriculum in {self.path.name}: {label}.",
            source=self.name,
        )


def make(argument: str | None, options: TeacherOptions) -> FileTeacher:
    """Registry factory for ``file:PATH``, ``file:builtin:NAME`` for a set the domain ships
    (checked when the domain reads it), or ``file:run:DIR`` for the curriculum of a run; the
    file (or folder) must exist."""
    spec = argument or ""
    if spec.startswith(BUILTIN_PREFIX):
        return FileTeacher(Path(spec), seed=options.seed)
    if spec.startswith(RUN_PREFIX):
        folder = Path(run_dir_of(spec))
        if not folder.is_dir():
            raise TeacherError(
                f"file teacher: no run folder at {str(folder)!r}; give file:run:DIR with the "
                "--out folder of a finished run"
            )
        return FileTeacher(Path(spec), seed=options.seed)
    path = Path(spec)
    if not path.is_file():
        raise TeacherError(
            f"file teacher: no case file at {str(path)!r}; give file:PATH (or "
            "file:builtin:NAME, file:run:DIR)"
        )
    return FileTeacher(path, seed=options.seed)


def check(argument: str) -> None:
    """Registry check of ``file:PATH``: a case file that exists. A case spec with a scheme
    (``file:run:DIR``) is the domain's to resolve; it is checked with the cases."""
    if ":" in argument.split("/", 1)[0]:
        return
    path = Path(argument)
    if not path.is_file():
        what = "a folder" if path.is_dir() else "missing"
        raise TeacherError(
            f"no case file at {str(path)!r} ({what}; looked in {path.resolve()}); give "
            "file:PATH of a case file"
        )
