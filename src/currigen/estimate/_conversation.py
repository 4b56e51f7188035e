"""The conversation a run will hold with its model, predicted without running anything.

The messages are rendered from the run's own prompt preset with the domain's real description,
so the text estimate is the text that will be sent; only the numbers inside the feedback and
the model's replies are stand-ins. The replies are the domain's expert cases (a case of the
real size) in the answer format the prompts ask for, with explanations of typical length. The
images are counted at the pixel size the renderer will draw them at.

Requests are predicted for answers that are accepted at once: every repair turn adds one more
request that resends the whole history (``--repair-tries`` bounds them).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache

from currigen.curriculum import RunConfig, StageFeedback, case_name
from currigen.curriculum._validation import ValidationRecord, run_validation_bag
from currigen.estimate._images import feedback_image_sizes
from currigen.estimate._tokens import image_tokens, text_tokens

__all__ = ["REPLY_CHARS", "Request", "predict_requests"]

REPLY_CHARS = {"understood": 350, "reasoning": 650}
"""Assumed length of the two explanations of a reply (characters): the paper asks for a short
paragraph each."""

QUALITY_PLACEHOLDER = 0.5
"""The numbers of the predicted feedback (every quality is shown with the same digits)."""


@dataclass(frozen=True)
class Request:
    """One predicted request and its answer.

    Attributes:
        text_tokens: Tokens of the text sent (system prompt and the whole history).
        image_tokens: Tokens of every image sent (earlier turns' images are sent again).
        images: Images sent.
        output_tokens: Tokens of the answer, thinking included.
    """

    text_tokens: int
    image_tokens: int
    images: int
    output_tokens: int

    @property
    def input_tokens(self) -> int:
        return self.text_tokens + self.image_tokens


@cache
def _plugin(name: str, options: str):
    from currigen.domains import make_plugin

    # Without held-out cases: an estimate never needs the test set.
    return make_plugin(name, None, json.loads(options))


def _reply(description, cases: list[str]) -> str:
    """An answer in the format the prompts ask for, with ``cases`` as its case(s)."""

    def one(text: str) -> dict:
        return {description.case_key: text, **{k: "x" * n for k, n in REPLY_CHARS.items()}}

    if len(cases) == 1:
        return json.dumps(one(cases[0]), indent=2)
    return json.dumps({"cases": [one(t) for t in cases]}, indent=2)


def _stand_in_cases(plugin, n: int) -> list[str]:
    """Cases of the real size: the domain's typical cases (navigation: its expert arenas)."""
    return [plugin.domain.case_text(c) for c in plugin.view.typical_cases(n)]


def _feedback(config: RunConfig, stage: int, png: bytes, validation_names) -> StageFeedback:
    names = tuple(case_name(i) for i in range(stage))
    values = (QUALITY_PLACEHOLDER,) * stage
    return StageFeedback(
        stage=stage,
        n_stages=config.stages,
        feedback=config.feedback,
        case_names=names,
        case_texts=("",) * stage,
        quality=values,
        fitness=values,
        best_fitness=0.5,
        quality_mean=QUALITY_PLACEHOLDER,
        newest_quality=QUALITY_PLACEHOLDER,
        progression_png=png,
        behaviour_png=png,
        validation=_validation(validation_names) if "v" in config.feedback else None,
        validation_png=png if "v" in config.feedback else None,
    )


def _validation(names: list[str]) -> ValidationRecord:
    """Validation numbers of typical length for modality ``v``, under the run's case names."""
    n = len(names)
    return ValidationRecord(
        case_names=names,
        quality=[QUALITY_PLACEHOLDER] * n,
        solved=[False] * n,
        quality_mean=QUALITY_PLACEHOLDER,
        archive_best_mean=QUALITY_PLACEHOLDER,
        archive_size=100,
    )


def _screen(stage: int, k: int) -> dict:
    """A hybrid teacher's screen note of typical length (see ``teachers.hybrid``)."""
    row = {
        "usable": True,
        "problem": "",
        "star": "0.500",
        "elite": "0.500",
        "solid": 4,
        "score": "0.50",
    }
    return {
        "name": case_name(stage),
        "count": k,
        "used": 1,
        "first": stage == 1,
        "elites": 8,
        "rows": [{"number": i + 1, **row} for i in range(k)],
        "reason": "x" * 120,
    }


def predict_requests(config: RunConfig, provider: str, thinking_budget: int | None):
    """The requests of one run of ``config`` (an LLM teacher), in order.

    Args:
        config: The run configuration.
        provider: The provider's name, for its image rule.
        thinking_budget: Extended-thinking budget, counted in full as output (a ceiling).
    """
    from currigen.teachers import check_spec, teacher_options
    from currigen.teachers._prompts import PromptBook

    plugin = _plugin(config.domain, json.dumps(config.optimizer, sort_keys=True))
    d = plugin.domain.describe()
    own = teacher_options(config.teacher, config.teacher_options)
    # Several cases per answer are screened, and the screen's table goes into the feedback.
    k = own.cases_per_answer() if hasattr(own, "cases_per_answer") else 1
    preset = getattr(own, "prompt", "paper")
    book = PromptBook(
        d, n_stages=config.stages, feedback=config.feedback, preset=preset, candidates=k
    )
    thinking = thinking_budget or 0
    cases = _stand_in_cases(plugin, config.stages * k)
    names = run_validation_bag(plugin.domain, config)[1] if "v" in config.feedback else []
    history = [book.system()]

    def ask(text: str, images: list[tuple[int, int]], answer: str, sent: list) -> Request:
        history.append(text)
        sent.extend(images)
        request = Request(
            text_tokens=text_tokens("".join(history)),
            image_tokens=sum(image_tokens(provider, w, h) for w, h in sent),
            images=len(sent),
            output_tokens=text_tokens(answer) + thinking,
        )
        history.append(answer)
        return request

    sent: list[tuple[int, int]] = []
    if check_spec(config.teacher).asks_once:
        return [ask(book.static(), [], _reply(d, cases[: config.stages]), sent)]
    png = b"(an image)"  # the prompt book passes images on; only their sizes count here
    requests = [ask(book.context(), [], _reply(d, cases[:k]), sent)]
    for stage in range(
        1, config.stage_count if config.administration == "batch" else config.stages
    ):
        screen = _screen(stage, k) if k > 1 else None
        text, _ = book.feedback(_feedback(config, stage, png, names), screen=screen)
        sizes = feedback_image_sizes(config, stage, plugin.view)
        answer = _reply(d, cases[stage * k : (stage + 1) * k])
        requests.append(ask(text, sizes, answer, sent))
    return requests
