"""``currigen prompt show`` prints a preset's messages; ``copy`` starts a folder of one's own."""

from __future__ import annotations

from click.testing import CliRunner

from currigen.cli.main import cli


def _invoke(*args):
    return CliRunner().invoke(cli, list(args))


def test_show_prints_the_paper_context_and_says_when_no_system_prompt_is_sent():
    context = _invoke("prompt", "show", "paper", "--feedback", "np")
    assert context.exit_code == 0
    assert context.output.startswith("# Designing the stages of a curriculum")
    assert "a plot, for you to read" in context.output and "second picture" not in context.output
    system = _invoke("prompt", "show", "paper", "--message", "system")
    assert "no system prompt" in system.output


def test_show_feedback_lists_the_images_the_modality_attaches():
    result = _invoke("prompt", "show", "guided", "--message", "feedback", "--after", "3")
    assert result.exit_code == 0
    assert "# Stage 3 of 8 is done" in result.output
    assert "[attached images: progression, behaviour]" in result.output


def test_copy_writes_a_folder_that_run_accepts_and_refuses_a_folder_in_use(tmp_path):
    target = tmp_path / "mine"
    assert _invoke("prompt", "copy", "paper", str(target)).exit_code == 0
    assert (target / "context.md").exists() and (target / "preset.toml").exists()
    shown = _invoke("prompt", "show", str(target), "--message", "repair")
    assert shown.exit_code == 0 and "row 7 has 14 characters" in shown.output  # the domain's words
    again = _invoke("prompt", "copy", "paper", str(target))
    assert again.exit_code == 2 and "is not empty" in again.output


def test_show_names_a_broken_folder_and_what_is_wrong(tmp_path):
    target = tmp_path / "mine"
    _invoke("prompt", "copy", "guided", str(target))
    (target / "static.md").write_text("{{ cases_count }}\n")
    result = _invoke("prompt", "show", str(target))
    assert result.exit_code != 0
    assert "static.md uses {{ cases_count }}" in result.output and "Traceback" not in result.output
