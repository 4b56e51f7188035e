"""``currigen prompt``: read the messages a preset sends, and copy a preset to edit it."""

from __future__ import annotations

from pathlib import Path

import click

from currigen.cli._errors import USAGE, CommandError
from currigen.curriculum._config import RunConfig
from currigen.curriculum._protocols import FEEDBACK_HELP, FEEDBACK_MODALITIES


def _domain(name: str):
    """The domain ``name`` (built without test cases: a prompt never shows them)."""
    from currigen.domains import make_plugin

    try:
        return make_plugin(name, None).domain
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--domain") from None


def _book(domain, preset: str, feedback: str, stages: int):
    from currigen.teachers._presets import PromptError, load_preset
    from currigen.teachers._prompts import PromptBook

    description = domain.describe()
    try:
        loaded = load_preset(preset)
        loaded.check(("system", "context", "feedback", "repair", "static"), domain=domain.name)
        return PromptBook(description, n_stages=stages, feedback=feedback, preset=loaded)
    except PromptError as exc:
        raise CommandError(str(exc), USAGE) from None


def _example_problem(domain):
    """A real problem of a made-up case: the domain's example with its middle character
    dropped, as the domain words it (a made-up problem if that is still a valid case)."""
    from currigen.curriculum import CaseError, CaseProblem

    text = domain.describe().example
    try:
        domain.parse_case(text[: len(text) // 2] + text[len(text) // 2 + 1 :], name="s1")
    except CaseError as exc:
        if exc.problems:
            return exc.problems[0]
    return CaseProblem("example", "(a made-up problem: the real message says what is wrong)")


def _example_feedback(domain, feedback: str, stages: int, after: int):
    """The feedback after stage ``after`` with made-up numbers (shown as such)."""
    from currigen.curriculum import CaseGenerator, StageFeedback
    from currigen.curriculum._validation import ValidationRecord

    quality = tuple(round(0.01 + 0.04 * i, 3) for i in range(after))
    validation = None
    if "v" in feedback:  # made-up numbers too, on three validation cases of the domain's own
        shown = [0.05, 0.21, 0.47]
        names = [f"v{i}" for i in range(3)]
        if isinstance(domain, CaseGenerator):
            cases = domain.validation_cases(seed=0, n=3)
            names = [str(getattr(c, "name", "") or n) for c, n in zip(cases, names, strict=True)]
        optimal = domain.describe().scale.optimal_below
        validation = ValidationRecord(
            case_names=names,
            quality=shown,
            solved=[q < optimal for q in shown],
            quality_mean=sum(shown) / 3,
            archive_best_mean=0.19,
            archive_size=60,
        )
    return StageFeedback(
        stage=after,
        n_stages=stages,
        feedback=feedback,
        case_names=tuple(f"s{i}" for i in range(after)),
        case_texts=("",) * after,
        quality=quality,
        fitness=quality,
        best_fitness=sum(quality) / after,
        quality_mean=sum(quality) / after,
        newest_quality=quality[-1],
        progression_png=b"",
        behaviour_png=b"",
        validation=validation,
        validation_png=b"" if validation else None,
    )


@click.group()
def prompt() -> None:
    """The prompt presets of the llm, llm-static and manual teachers.

    Built in: paper (the paper's prompts in our words, nothing added; the default) and guided
    (a richer text). `currigen run --prompt DIR` uses a folder of your own templates; start
    from `currigen prompt copy paper DIR` (docs/prompts.md lists every value a template gets).
    """


@prompt.command()
@click.argument("preset", default="paper")
@click.option(
    "--feedback",
    type=click.Choice(FEEDBACK_MODALITIES),
    default="npb",
    show_default=True,
    help=FEEDBACK_HELP,
)
@click.option(
    "--stages", default=8, show_default=True, type=click.IntRange(2, 100), help="Stages of the run."
)
@click.option(
    "--message",
    type=click.Choice(["system", "context", "feedback", "repair", "static"]),
    default="context",
    show_default=True,
    help="Which message to show.",
)
@click.option(
    "--after",
    default=2,
    show_default=True,
    type=click.IntRange(1, 99),
    help="For --message feedback: the stage just finished.",
)
@click.option(
    "--domain",
    "domain_name",
    default=RunConfig.model_fields["domain"].default,
    show_default=True,
    help="The domain whose description fills the templates.",
)
def show(
    preset: str, feedback: str, stages: int, message: str, after: int, domain_name: str
) -> None:
    """Print one message of PRESET (a name or a folder) as a model would receive it.

    Feedback and repair messages are filled with made-up numbers and problems.
    """
    from currigen.curriculum import CaseProposal, CaseRejection

    domain = _domain(domain_name)
    book = _book(domain, preset, feedback, stages)
    if message == "feedback":
        shown = _example_feedback(domain, feedback, stages, min(after, stages - 1))
        text, images = book.feedback(shown)
        labels = ", ".join(label for label, _ in images) or "none"
        text += f"\n[attached images: {labels}]\n"
    elif message == "repair":
        problem = _example_problem(domain)
        bad = CaseRejection(2, CaseProposal("", "", "", "llm"), (problem,), 1, 1)
        text = book.repair(bad)
    else:
        text = getattr(book, message)() or "(no system prompt: none is sent)\n"
    click.echo(text.rstrip("\n"))


@prompt.command()
@click.argument("preset")
@click.argument("folder", type=click.Path(path_type=Path))
def copy(preset: str, folder: Path) -> None:
    """Copy the templates of PRESET into FOLDER, to edit and use with --prompt FOLDER."""
    from currigen.teachers._presets import PromptError, load_preset, save_preset

    if folder.exists() and (not folder.is_dir() or any(folder.iterdir())):
        raise CommandError(f"{folder} is not empty (or not a folder); choose a new folder", USAGE)
    try:
        save_preset(load_preset(preset), folder)
    except PromptError as exc:
        raise CommandError(str(exc), USAGE) from None
    click.echo(f"{folder}: {', '.join(sorted(p.name for p in folder.iterdir()))}")
