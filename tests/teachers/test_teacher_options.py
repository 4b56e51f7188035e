"""A teacher's own option is one file: this one.

The ``stepper`` teacher below declares its option ``steps`` (a pydantic model), registers
itself, and is then run by ``currigen run --teacher-option`` and by a campaign's
``teacher_options`` table, with no change to any other file. Unknown or bad options are refused
with the teacher, the option and the valid ones named.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner
from pydantic import Field

from currigen.cli.main import cli
from currigen.curriculum import CaseProposal, TeacherOptions
from currigen.teachers import OptionsModel, TeacherBase, register_teacher
from currigen.teachers._registry import _REGISTRY


class StepperOptions(OptionsModel):
    steps: int = Field(1, ge=1, le=5, description="mutations from one case to the next")


class Stepper(TeacherBase):
    """Case 1 is the domain's example; each next case is ``steps`` mutations further."""

    name = "stepper"

    def __init__(self, *, steps: int, seed: int):
        super().__init__(seed=seed)
        self.steps = steps

    def _propose(self, stage: int) -> CaseProposal:
        domain = self.context.domain
        case = domain.parse_case(self.context.description.example, name="example")
        for k in range(2, stage + 1):
            for _ in range(self.steps):
                case = domain.mutate_case(case, self.rng(k), name=f"step{k}")
        return CaseProposal(
            case_text=domain.case_text(case),
            understood="This teacher does not read the feedback.",
            reasoning=f"Stage {stage}: {self.steps} mutation(s) per stage.",
            source=self.name,
        )


def make(argument: str | None, options: TeacherOptions) -> Stepper:
    return Stepper(steps=StepperOptions.of(options, "stepper").steps, seed=options.seed)


@pytest.fixture
def stepper():
    register_teacher("stepper", make, options=StepperOptions, summary="mutations per stage")
    yield
    _REGISTRY.pop("stepper")


RUN = ["run", "--teacher", "stepper", "--stages", "2", "--evals", "40", "-q", "--no-report"]


def _reasons(run: Path) -> list[str]:
    cases = sorted(run.glob("stages/stage_*/case.json"))
    return [json.loads(p.read_text())["reasoning"] for p in cases]


def test_currigen_run_gives_the_teacher_its_own_option(stepper, tmp_path):
    out = tmp_path / "run"
    result = CliRunner().invoke(cli, [*RUN, "--teacher-option", "steps=3", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert json.loads((out / "config.json").read_text())["teacher_options"] == {"steps": 3}
    assert _reasons(out)[-1] == "Stage 2: 3 mutation(s) per stage."


@pytest.mark.parametrize(
    ("pair", "message"),
    [
        ("stepz=3", "teacher 'stepper' has no option 'stepz' (the options of 'stepper': steps)"),
        ("steps=9", "teacher 'stepper', option 'steps': Input should be less than or equal to 5"),
        ("steps", "--teacher-option 'steps': write KEY=VALUE"),
    ],
)
def test_an_option_the_teacher_does_not_take_is_refused_naming_it(stepper, tmp_path, pair, message):
    out = tmp_path / "run"
    result = CliRunner().invoke(cli, [*RUN, "--teacher-option", pair, "--out", str(out)])
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output
    assert not out.exists()


def _campaign(tmp_path: Path, options: str) -> Path:
    path = tmp_path / "campaign.toml"
    path.write_text(
        '[campaign]\nname = "steps"\nrepetitions = 1\nseed = 1\nstages = 2\nevaluations = 40\n'
        f'\n[[methods]]\nname = "stepper"\nteacher = "stepper"\nteacher_options = {options}\n'
    )
    return path


def test_a_campaign_gives_the_teacher_its_own_option(stepper, tmp_path):
    out = tmp_path / "campaign"
    args = ["campaign", str(_campaign(tmp_path, "{ steps = 2 }")), "--out", str(out)]
    result = CliRunner().invoke(cli, [*args, "--executor", "serial", "--no-analysis", "-q"])
    assert result.exit_code == 0, result.output
    run = out / "runs" / "stepper" / "rep_01"
    assert json.loads((run / "config.json").read_text())["teacher_options"] == {"steps": 2}
    assert _reasons(run)[-1] == "Stage 2: 2 mutation(s) per stage."


def test_a_campaign_with_an_option_the_teacher_does_not_take_names_the_method_and_option(
    stepper, tmp_path
):
    args = ["campaign", str(_campaign(tmp_path, "{ stepz = 2 }")), "--dry-run"]
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 2, result.output
    assert "method 'stepper' (methods[0]).teacher_options: teacher 'stepper' has no option" in (
        result.output
    )
    assert "Traceback" not in result.output
