"""Prompt presets: every template renders, the paper preset says what the paper's prompts said
and nothing more, and a user's own template folder is checked before a run starts."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from currigen.curriculum import (
    CaseProblem,
    CaseProposal,
    CaseRejection,
    StageFeedback,
    TeacherError,
)
from currigen.curriculum._protocols import FEEDBACK_MODALITIES
from currigen.curriculum._validation import ValidationRecord
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation._plots import PROGRESSION_KEY
from currigen.domains.navigation.arena._render import picture_key
from currigen.teachers._presets import (
    BUILTIN_PRESETS,
    TEMPLATES,
    PromptError,
    load_preset,
    save_preset,
)
from currigen.teachers._prompts import PromptBook

MODALITIES = FEEDBACK_MODALITIES
PNG = b"\x89PNG\r\n\x1a\n"
VALIDATION = ValidationRecord(case_names=["v0_open", "v1_maze"], quality=[0.31234, 0.0456],
                              solved=[False, True], quality_mean=0.17897, archive_best_mean=0.1234,
                              archive_size=57)  # fmt: skip


def feedback_of(feedback: str, n_stages: int = 8) -> StageFeedback:
    validation = VALIDATION if "v" in feedback else None
    return StageFeedback(3, n_stages, feedback, ("s0", "s1", "s2"), ("a", "b", "c"),
                         (0.0, 0.41234, 0.023), (0, 0, 0), 0.2, 0.14511, 0.023,
                         progression_png=PNG, behaviour_png=PNG, validation=validation,
                         validation_png=PNG if validation else None)  # fmt: skip


REJECTION = CaseRejection(
    2, CaseProposal("ee|ee", "", "", "llm"), (CaseProblem("x", "bad", "row 1"),), 1, 1
)


def messages(preset: str, feedback: str, n_stages: int = 8) -> dict[str, str]:
    """Every message a run can send, by name."""
    book = PromptBook(NavigationDomain().describe(), n_stages=n_stages, feedback=feedback,
                      preset=preset)  # fmt: skip
    text, _ = book.feedback(feedback_of(feedback, n_stages))
    return {
        "system": book.system(),
        "context": book.context(),
        "feedback": text,
        "repair": book.repair(REJECTION),
        "repair_list": book.repair(REJECTION, target="list"),
        "repair_list_entry": book.repair(REJECTION, target="list_entry"),
        "static": book.static(),
    }


def section(text: str, title: str) -> str:
    """The body of the markdown section ``## title...`` up to the next heading."""
    match = re.search(rf"^## {re.escape(title)}[^\n]*\n(.*?)(?=^## |\Z)", text, re.M | re.S)
    assert match, f"no section {title!r}"
    return match.group(1)


# every preset ---------------------------------------------------------------------------------
@pytest.mark.parametrize("feedback", MODALITIES)
@pytest.mark.parametrize("preset", BUILTIN_PRESETS)
def test_every_template_of_every_preset_renders_completely_for_every_modality(preset, feedback):
    load_preset(preset).check(TEMPLATES, domain="navigation")
    book = PromptBook(NavigationDomain().describe(), n_stages=8, feedback=feedback,
                      preset=preset)  # fmt: skip
    text, images = book.feedback(feedback_of(feedback))
    assert [label for label, _ in images] == {
        "n": [],
        "np": ["progression"],
        "npb": ["progression", "behaviour"],
        "nv": [],
        "npv": ["progression"],
        "npbv": ["progression", "behaviour", "validation"],
    }[feedback]
    for name, message in messages(preset, feedback).items():
        assert "{{" not in message and "{%" not in message and "{#" not in message, name
        assert "$" not in message and "None" not in message, name
        if name != "system":  # the system prompt is sent stripped, or not at all
            assert message == message.strip() + "\n", name
        assert "\n\n\n" not in message, name
    assert "bad" in messages(preset, feedback)["repair"]


@pytest.mark.parametrize("feedback", MODALITIES)
@pytest.mark.parametrize("preset", BUILTIN_PRESETS)
def test_no_preset_shows_its_example_in_a_code_fence_and_each_asks_for_none(preset, feedback):
    sent = messages(preset, feedback)
    for name in ("context", "static"):
        assert "```" not in sent[name]
        assert "no code fences" in sent[name] or "without code fences" in sent[name]
        example = re.search(r'\{\s*"(grid|cases)".*?\n\}', sent[name], re.S)
        assert example, f"{name} has no example object"


@pytest.mark.parametrize("feedback", MODALITIES)
@pytest.mark.parametrize("preset", BUILTIN_PRESETS)
def test_the_feedback_explanation_describes_the_pictures_as_they_are_drawn(preset, feedback):
    context = messages(preset, feedback)["context"]
    assert (PROGRESSION_KEY in context) == ("p" in feedback)
    assert (picture_key() in context) == ("b" in feedback)


@pytest.mark.parametrize("feedback", MODALITIES)
@pytest.mark.parametrize("preset", BUILTIN_PRESETS)
def test_the_validation_signal_is_explained_and_sent_exactly_with_modality_v(preset, feedback):
    sent = messages(preset, feedback)
    numbers = "v0_open 0.312" in sent["feedback"] or "| v0_open | 0.312 |" in sent["feedback"]
    assert numbers == ("v" in feedback)
    for value in ("0.179", "0.123", "57"):
        assert (value in sent["feedback"]) == ("v" in feedback), value
    assert ("never" in sent["context"] and "validation" in sent["context"]) == ("v" in feedback)
    assert ("third" in sent["context"]) == ("v" in feedback and "b" in feedback)


def test_modality_v_refuses_a_template_folder_that_cannot_show_the_validation_numbers(tmp_path):
    folder = tmp_path / "mine"
    save_preset(load_preset("paper"), folder)
    feedback = folder / "feedback.md"
    feedback.write_text(feedback.read_text().replace("validation", "checking"))
    PromptBook(NavigationDomain().describe(), n_stages=8, feedback="npb", preset=str(folder))
    with pytest.raises(PromptError, match="validation"):
        PromptBook(NavigationDomain().describe(), n_stages=8, feedback="npbv", preset=str(folder))


# the paper preset -------------------------------------------------------------------------------
@pytest.mark.parametrize("feedback", MODALITIES)
def test_the_paper_context_covers_every_element_of_the_papers_contextualization(feedback):
    text = messages("paper", feedback)["context"]
    low = text.lower()
    # the role, the task, and generalization to arenas never shown
    assert "design stages for curriculum learning in evolutionary control" in low
    assert "differential-drive robot" in low and "two-dimensional arena" in low
    assert "the start 's'" in text and "the target 't'" in text and "the walls 'w'" in text
    assert "any arena" in low and "generalizes on test arenas" in low
    # the designer does not take part in the optimization
    assert "no part in the optimization" in low
    # quality, lower is better, and its two thresholds
    quality = section(text, "Quality")
    assert "distance from the robot to the target" in quality and "lower" in quality
    assert "under 0.1 is optimal" in quality and "under 0.3" in quality and "solid" in quality
    # the three numbers of the feedback, and the plots of the modality
    fb = section(text, "The feedback you will get")
    assert "newest stage" in fb and "each stage so far" in fb and "average quality" in fb
    assert ("plot, for you to read and not to reproduce" in fb) == ("p" in feedback)
    assert ("how the grid string corresponds to the layout" in fb) == ("b" in feedback)
    # which wall configurations made real challenges; vary the designs
    assert "which wall configurations made real challenges" in fb
    assert "designs that vary, rather than repeat" in fb
    # the response keys, and "understood" reads the images the modality sends
    answer = section(text, "What to send back")
    assert all(f'"{key}"' in answer for key in ("grid", "understood", "reasoning"))
    images = "all three images" if "v" in feedback else "both images"
    assert (images in answer) == ("b" in feedback)
    assert ("the plot" in answer) == ("p" in feedback and "b" not in feedback)
    # the grid format and the hard constraints, with the flood fill to run
    assert "15 rows and 15 columns" in section(text, "Grid format")
    hard = section(text, "Hard constraints")
    assert "Exactly one 's' and exactly one 't'" in hard
    assert "flood fill" in hard and "4-connected" in hard and "breadth-first" in hard
    assert "The positions of 's' and 't' change from one stage to another" in hard
    assert "Do not put a frame in the grid" in hard
    assert "All rows have the same length" in hard
    # one complete example, and the JSON object only
    # the shape with <...> placeholders, then one complete example
    assert text.count('"understood": "<') == 1 and text.count('"understood": "') == 2
    assert "no other text, no code fences" in section(text, "Last instruction")


@pytest.mark.parametrize("feedback", MODALITIES)
def test_the_paper_preset_says_nothing_that_the_papers_prompts_did_not(feedback):
    sent = messages("paper", feedback)
    assert sent["system"] == ""  # the paper's authors typed into a chat window
    for name, text in sent.items():
        low = text.lower()
        # no advice on ordering difficulty
        for added in ("easy", "easier", "harder", "simple first", "learnable", "accumulate"):
            assert added not in low, (name, added)
        # no robot details beyond the paper's
        for added in ("radius", "0.02 m", "600", "0.01 m", "sensor", "rays", "facing", "1/15",
                      "metre", "wheel", "formula"):  # fmt: skip
            assert added not in low, (name, added)
        # no explanation of how walls are built from the grid
        for added in ("run of 'w'", "thin wall", "short wall", "lone 'w'", "segment"):
            assert added not in low, (name, added)


@pytest.mark.parametrize("feedback", MODALITIES)
def test_the_paper_preset_never_tells_the_curriculum_length_or_the_stage_number(feedback):
    eight, thirteen = messages("paper", feedback, 8), messages("paper", feedback, 13)
    for name in ("context", "feedback", "repair", "repair_list_entry"):
        assert eight[name] == thirteen[name], name
    for text in (eight["context"], eight["feedback"]):
        assert not re.search(r"\b(8|eight)\b", text)
        assert not re.search(r"stage \d", text.lower())
    # the static baseline asks for the whole curriculum, so it must give its length
    assert "all 8 stages" in eight["static"] and "exactly 8 objects" in eight["static"]


@pytest.mark.parametrize("feedback", MODALITIES)
def test_the_paper_feedback_gives_the_three_numbers_and_restates_the_rules(feedback):
    text = messages("paper", feedback)["feedback"]
    assert "on the newest stage (s2): 0.023\n" in text
    assert "on each stage so far: s0 0.000, s1 0.412, s2 0.023\n" in text
    assert "average quality over all stages: 0.145\n" in text
    reminder = section(text, "Reminder")
    assert "change the positions of 's' and 't' from stage to stage" in reminder
    assert "4-connected path" in reminder and "exactly one 's' and one 't'" in reminder
    assert "Every row has exactly 15 characters" in section(text, "Row length")
    attached = {"n": None, "np": "The plot is attached", "npb": "Both images are attached"}
    for mode, note in attached.items():
        if note and mode == feedback:
            assert note in reminder and "do not reproduce" in reminder
    if feedback == "n":
        assert "attached" not in text


def test_a_correction_never_claims_that_images_are_attached():
    for feedback in MODALITIES:
        for name in ("repair", "repair_list", "repair_list_entry"):
            assert "attached" not in messages("paper", feedback)[name]


# the guided preset ------------------------------------------------------------------------------
def test_the_guided_preset_keeps_its_richer_text():
    sent = messages("guided", "npb")
    assert sent["system"].startswith("You design training curricula")
    assert "# A curriculum of 8 arenas" in sent["context"]
    assert "Start easy" in sent["context"] and "radius 0.02 m" in sent["context"]
    assert "a run of 'w' cells in a row or column becomes one thin wall" in sent["context"]
    assert sent["feedback"].startswith("# Stage 3 of 8 is done")
    assert "| s1 | 0.412 |" in sent["feedback"]
    assert "mean over the training set: 0.145" in sent["feedback"]
    assert "# Your list of 8 arenas cannot be used" in sent["repair_list"]
    assert '"cases" holds a list of all 8 objects' in sent["repair_list"]


# a folder of one's own --------------------------------------------------------------------------
@pytest.fixture
def folder(tmp_path) -> Path:
    target = tmp_path / "my-prompts"
    save_preset(load_preset("paper"), target)
    return target


def test_a_copied_preset_folder_loads_and_renders_like_the_original(folder):
    mine = load_preset(str(folder))
    mine.check(TEMPLATES, domain="navigation")
    assert mine.name == str(folder.resolve()) and not mine.builtin
    book = PromptBook(NavigationDomain().describe(), n_stages=8, feedback="npb", preset=mine)
    assert book.context() == messages("paper", "npb")["context"]


def test_a_missing_template_is_named_with_the_files_a_folder_needs(folder):
    (folder / "feedback.md").unlink()
    with pytest.raises(PromptError, match=r"feedback\.md is missing.*context\.md"):
        load_preset(str(folder)).check(TEMPLATES)


def test_a_template_that_leaves_out_a_required_value_is_refused_naming_file_and_value(folder):
    text = (folder / "feedback.md").read_text().replace("{{ mean_quality }}", "?")
    (folder / "feedback.md").write_text(text)
    with pytest.raises(PromptError) as error:
        load_preset(str(folder)).check(TEMPLATES)
    assert str(folder / "feedback.md") in str(error.value)
    assert "{{ mean_quality }}" in str(error.value) and "mean quality" in str(error.value)


def test_an_unknown_value_is_refused_naming_file_value_and_the_values_it_may_use(folder):
    (folder / "context.md").write_text((folder / "context.md").read_text() + "{{ n_stage }}\n")
    with pytest.raises(PromptError) as error:
        load_preset(str(folder)).check(TEMPLATES)
    message = str(error.value)
    assert str(folder / "context.md") in message and "{{ n_stage }}" in message
    assert "n_stages" in message and "first_name" in message


def test_a_value_used_only_inside_a_partial_is_checked_too(folder):
    (folder / "_row_check.md").write_text("{{ newest }}\n")  # repair.md is not given newest
    with pytest.raises(PromptError, match=r"repair\.md uses \{\{ newest \}\}"):
        load_preset(str(folder)).check(["repair"])


def test_a_template_syntax_error_names_file_and_line(folder):
    (folder / "static.md").write_text("line one\n{% if feedback %}\nnever closed\n")
    with pytest.raises(PromptError, match=r"static\.md, line \d+: template syntax error"):
        load_preset(str(folder)).check(TEMPLATES)


def test_an_included_partial_that_is_missing_is_named(folder):
    (folder / "_grid.md").unlink()
    with pytest.raises(PromptError, match=r"context\.md includes _grid\.md, which is missing"):
        load_preset(str(folder)).check(TEMPLATES)


def test_a_preset_written_for_another_domain_is_refused_before_it_is_used(folder):
    (folder / "preset.toml").write_text('domains = ["lander"]\n')
    with pytest.raises(PromptError, match="written for the lander domain.*--prompt guided"):
        load_preset(str(folder)).check(TEMPLATES, domain="navigation")


def test_a_bad_preset_toml_is_named(folder):
    (folder / "preset.toml").write_text("domain = 3\n")
    with pytest.raises(PromptError, match="unknown key 'domain'"):
        load_preset(str(folder))


def test_a_prompt_that_is_neither_a_preset_nor_a_folder_lists_the_presets(tmp_path):
    with pytest.raises(PromptError, match="neither a built-in preset .paper, guided."):
        load_preset(str(tmp_path / "nope"))


def test_a_teacher_built_with_an_unusable_folder_fails_with_a_teacher_error(folder):
    from currigen.teachers._chat import ChatTeacher

    (folder / "repair.md").write_text("no problems named here\n")
    with pytest.raises(TeacherError, match=r"cannot use its prompts.*repair\.md never uses"):
        ChatTeacher(answerer=None, prompt=str(folder))


def test_the_static_teacher_needs_no_feedback_template(folder):
    from currigen.teachers.llm_static import StaticLLMTeacher

    (folder / "feedback.md").unlink()
    (folder / "context.md").unlink()
    StaticLLMTeacher(answerer=None, prompt=str(folder))  # no error: it sends neither


def test_save_preset_writes_a_folder_that_loads_back_identically(tmp_path, folder):
    again = tmp_path / "again"
    save_preset(load_preset(str(folder)), again)
    a, b = load_preset(str(folder)), load_preset(str(again))
    assert a.sources == b.sources and a.domains == b.domains == ("navigation",)
    assert shutil.os.path.exists(again / "preset.toml")
