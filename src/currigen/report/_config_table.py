"""The run configuration as a table people can read: what each setting means, its value in
words and units, and whether it is the default.

No raw Python or JSON reaches the page: ``None`` becomes what it means for that setting
("the renderer's own size", "not used by this teacher"), dictionaries become ``key = value``
lists, and settings a teacher ignores say so.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from currigen.curriculum import RunConfig, set_specs
from currigen.report._html import esc

_MODALITIES = {
    "n": "n: numbers only",
    "np": "np: numbers + progression plot",
    "npb": "np + the behaviour image (trajectories of s*)",
}
_FALLBACKS = {
    "repair": "repair: the domain's minimal repair, else a random case",
    "stop": "stop: the run fails and names the problems",
}


def _count(value: Any, unit: str) -> str:
    return f"{value:,} {unit}" if isinstance(value, int) else str(value)


def _pairs(mapping: Mapping[str, Any]) -> str:
    return "; ".join(f"{k} = {_plain(v)}" for k, v in mapping.items())


def _plain(value: Any) -> str:
    """Any value as words: lists joined, mappings as ``key = value``, None as a dash."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, Mapping):
        return _pairs(value) or "-"
    if isinstance(value, list | tuple):
        return ", ".join(_plain(v) for v in value) or "-"
    return f"{value:,}" if isinstance(value, int) else str(value)


def _provider(value: Any) -> str:
    if not value:
        return "none given"
    settings = dict(value)
    parts = [str(settings.pop("name", settings.pop("provider", "?")))]
    if settings.get("model"):
        parts.append(f"model {settings.pop('model')}")
    if settings.get("base_url"):
        parts.append(f"endpoint {settings.pop('base_url')}")
    if settings.get("api_key_env"):
        parts.append(f"key from ${settings.pop('api_key_env')}")
    rest = {k: v for k, v in settings.items() if v not in (None, {}, [])}
    return ", ".join(parts) + (f"; {_pairs(rest)}" if rest else "")


def _feedback(value: Any, config: Mapping[str, Any]) -> str:
    if value is None:
        return "none: this teacher is sent no plots or images"
    text = _MODALITIES.get(value, str(value))
    if not _reads_feedback(config):
        return f"not used by this teacher (recorded: {value})"
    return text


def _reads_feedback(config: Mapping[str, Any]) -> bool:
    from currigen.teachers import split_spec, teacher_plugin

    plugin = teacher_plugin(split_spec(str(config.get("teacher", "")))[0])
    return plugin is None or plugin.feedback_modality


def _prompt(value: Any) -> str:
    return {"paper": "paper: the paper's prompts", "guided": "guided: the richer preset"}.get(
        value, f"templates in {value}"
    )


def _batch(value: Any, config: Mapping[str, Any]) -> str:
    if config.get("administration") != "batch":
        return "- (progressive run)"
    return _count(value, "evaluations in the one batch stage")


def _optimizer(value: Any, _config: Mapping[str, Any]) -> str:
    return _pairs(value) if value else "the domain's defaults (MAP-Elites settings)"


def _top_k(value: Any, config: Mapping[str, Any]) -> str:
    return (
        f"{value} elites: an adaptive teacher (procedural, hybrid) scores candidate cases with "
        "the best policies of the archive (s* and the next ones); other teachers ignore it"
    )


def _image_size(value: Any, config: Mapping[str, Any]) -> str:
    if not _reads_feedback(config) or config.get("feedback") in (None, "n"):
        return "not used: no images are sent"
    return "the renderer's own size (1200 px wide sheets)" if value is None else f"{value} px"


def _pictures(value: Any, config: Mapping[str, Any]) -> str:
    if value == "sent":
        return (
            "sent: the run drew only the pictures its teacher was sent; the report drew the "
            "others from the saved stages (no number depends on it)"
        )
    return "all: every stage's pictures drawn as the run went"


def _validation_size(value: Any, config: Mapping[str, Any]) -> str:
    # The run's validation bag is the one feedback modality v sends; a teacher's own bag (the
    # procedural teacher's screen) is a teacher option, listed with the teacher's rows.
    if "v" not in str(config.get("feedback") or ""):
        return (
            "not used: the run's validation bag is sent only with feedback nv, npv or npbv "
            "(a teacher's own validation bag is among its options)"
        )
    return _count(value, "cases in the validation bag sent with the feedback")


def _validation_seed(value: Any, config: Mapping[str, Any]) -> str:
    if "v" not in str(config.get("feedback") or ""):
        return "not used: no validation bag is sent"
    return "derived from the run seed" if value is None else str(value)


def _select(value: Any, config: Mapping[str, Any]) -> str:
    if value == "validation":
        return "validation: best.json holds s_v, the archive member best on the selection bag"
    return "train: best.json holds s*, the archive member best on the training bag"


#: setting -> (label, how its value reads). Order is the table's order; a setting that a
#: run directory of another version lacks is left out, one this table does not know is shown
#: as plain words.
_ROWS: dict[str, tuple[str, Callable[[Any, Mapping[str, Any]], str]]] = {
    "teacher": ("teacher", lambda v, c: str(v)),
    "feedback": ("feedback modality", _feedback),
    "domain": ("domain", lambda v, c: str(v)),
    "stages": ("stages", lambda v, c: _count(v, "stages, one new case each")),
    "evaluations": ("evaluations", lambda v, c: _count(v, "fitness evaluations per stage")),
    "seed": ("seed", lambda v, c: f"{v} (every stage and teacher seed derives from it)"),
    "test_cases": (
        "test cases",
        lambda v, c: f"{', '.join(set_specs(v))} (never shown to teacher or optimizer)",
    ),
    "administration": ("administration", lambda v, c: str(v)),
    "batch_evaluations": ("batch budget", _batch),
    "repair_tries": ("repair tries", lambda v, c: _count(v, "times an invalid case goes back")),
    "repair_fallback": ("after the tries", lambda v, c: _FALLBACKS.get(v, str(v))),
    "optimizer": ("optimizer options", _optimizer),
    "top_k": ("top_k (probe)", _top_k),
    "image_size": ("image size", _image_size),
    "pictures": ("stage pictures", _pictures),
    "validation_size": ("validation bag (modality v)", _validation_size),
    "validation_seed": ("validation seed (modality v)", _validation_seed),
    "select": ("final policy", _select),
    "selection_size": (
        "selection bag",
        lambda v, c: _count(v, "cases that pick s_v (never test cases)"),
    ),
}


#: How the value of a setting the run's teacher ignores begins.
_UNUSED = ("not used", "none: this teacher")


def _default(name: str) -> Any:
    field = RunConfig.model_fields.get(name)
    return None if field is None else field.get_default(call_default_factory=True)


#: How the value of a teacher option reads, for the options that have words of their own.
_OPTION_WORDS: dict[str, Callable[[Any], str]] = {"provider": _provider, "prompt": _prompt}


def _row(label: str, shown: str, mark: str) -> str:
    return f'<tr><th scope="row">{esc(label)}</th><td>{esc(shown)}</td><td>{mark}</td></tr>'


_DEFAULT = '<span class="default">default</span>'


def _teacher_rows(config: Mapping[str, Any]) -> list[str]:
    """One row per option of the run's teacher: the given ones, then its defaults.

    The teacher's options model gives the labels and the defaults; for a teacher this version
    does not know, the recorded options are shown as they are.
    """
    from currigen.teachers import check_spec, options_model

    given = dict(config.get("teacher_options") or {})
    try:
        fields = options_model(check_spec(str(config.get("teacher", "")))).model_fields
    except Exception:  # noqa: BLE001 - an unknown or broken teacher: show what was recorded
        fields = {}
    rows = []
    for name in [*fields, *(k for k in given if k not in fields)]:
        field = fields.get(name)
        value = given[name] if name in given else field.get_default(call_default_factory=True)
        shown = _OPTION_WORDS.get(name, _plain)(value)
        if field is not None and field.description:
            shown += f" ({field.description})"
        rows.append(_row(f"teacher option {name}", shown, "set" if name in given else _DEFAULT))
    return rows


def config_table(config: Mapping[str, Any], provenance: Mapping[str, Any]) -> str:
    """The configuration table; ``provenance`` (format, version) goes in its caption."""
    from currigen._legacy import upgrade_run_config

    config = upgrade_run_config(dict(config))
    rows = []
    names = [*_ROWS, *(k for k in config if k not in _ROWS and k != "teacher_options")]
    for name in names:
        if name not in config:
            continue
        value = config[name]
        label, reads = _ROWS.get(name, (name.replace("_", " "), lambda v, c: _plain(v)))
        shown = reads(value, config)
        is_default = name in RunConfig.model_fields and value == _default(name)
        mark = _DEFAULT if is_default else "set"
        if shown.startswith(_UNUSED):  # whether the user set it does not matter
            mark = '<span class="default">-</span>'
        rows.append(_row(label, shown, mark))
        if name == "teacher":
            rows += _teacher_rows(config)
    written = []
    if provenance.get("currigen_version"):
        written.append(f"currigen {provenance['currigen_version']}")
    written += [f"{k} {provenance[k]}" for k in ("format", "backend") if provenance.get(k)]
    caption = f"<caption>written by {esc(', '.join(written))}</caption>" if written else ""
    return (
        f'<div class="scroll"><table class="config">{caption}<thead><tr><th>setting</th>'
        "<th>value</th><th>default or set</th></tr></thead>"
        f"<tbody>{''.join(rows)}</tbody></table></div>"
    )


def totals_table(totals: Mapping[str, Any], config: Mapping[str, Any]) -> str:
    """Wall time, evaluations, tokens and cost in words (no ``None``)."""
    seconds = totals.get("wall_time_s")
    tokens_in, tokens_out = totals.get("input_tokens") or 0, totals.get("output_tokens") or 0
    cost = totals.get("cost_usd")
    if cost is not None:
        cost_text = f"{cost:.4f} USD"
    elif tokens_in or tokens_out:
        cost_text = "unknown: no price is known for this model"
    else:
        cost_text = "none: no language model was called"
    teacher = totals.get("teacher_time_s")
    rows = [
        ("optimizer time", duration(seconds) if isinstance(seconds, int | float) else "-"),
        *([("teacher time", duration(teacher))] if isinstance(teacher, int | float) else []),
        ("fitness evaluations", _plain(totals.get("evaluations"))),
        ("tokens", f"{tokens_in:,} in, {tokens_out:,} out"),
        ("cost", cost_text),
    ]
    body = "".join(f'<tr><th scope="row">{esc(k)}</th><td>{esc(v)}</td></tr>' for k, v in rows)
    return f'<div class="scroll"><table class="config"><tbody>{body}</tbody></table></div>'


def duration(seconds: float) -> str:
    """``"89.8 s"``, ``"12 min 5 s"``, ``"2 h 3 min"``."""
    if seconds < 120:
        return f"{seconds:.1f} s"
    minutes, secs = divmod(round(seconds), 60)
    if minutes < 120:
        return f"{minutes} min {secs} s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours} h {minutes} min"
