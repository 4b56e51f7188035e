"""Fuzz: campaign TOML files and run configurations.

Invariant (campaigns): ``load_campaign`` either returns a campaign that the independent
validator below accepts, or raises CampaignError with a short message naming the file; never
another exception, never an invalid campaign accepted, never a valid one rejected, and never a
hang (every bound the validator states keeps the loader's work small).

Invariant (run configurations): ``RunConfig.model_validate`` either returns a configuration
the validator accepts or raises pydantic's ValidationError.

The validator reads the TOML with the standard library and decides from the documented rules
(the ``Campaign`` and ``RunConfig`` docstrings and campaigns/), sharing no code with the
loader. Files named by teacher specs and test-arena sets are made by the fixture, which knows
which of them are good.
"""

from __future__ import annotations

import re
import tomllib

import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import ValidationError
from strategies import hostile_text
from toml_text import document

from currigen.curriculum import RunConfig
from currigen.domains.navigation.arena import load_builtin
from currigen.experiments import CampaignError, load_campaign
from reliability import checked, count, fuzz_settings

QUICK = 120
MAX_SEED = 2**63 - 1
MAX_EVALUATIONS = 10**7  # currigen.curriculum.MAX_EVALUATIONS, restated: the oracle is independent
MAX_BATCH_EVALUATIONS = 10**9
NAME = re.compile(r"^[a-z0-9][a-z0-9_-]*$")
OFFLINE = {"expert", "random", "procedural", "procedural:v1", "procedural:v2"}
LLM = {"llm", "llm-static", "hybrid"}
PROMPTED = LLM | {"manual"}
CAMPAIGN_KEYS = {
    "name", "description", "repetitions", "seed", "seeds", "stages", "evaluations", "test_arenas"
}  # fmt: skip
METHOD_KEYS = {
    "name", "label", "teacher", "feedback", "provider", "model", "base_url", "api_key_env",
    "provider_options", "prompt", "overrides",
}  # fmt: skip
#: RunConfig fields the generator overrides, with their documented integer ranges.
INT_FIELDS = {"repair_tries": (0, 10), "stages": (1, 100), "top_k": (1, None)}


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    root = tmp_path_factory.mktemp("campaign_files")
    expert = load_builtin("expert")
    (root / "good.txt").write_text("".join(f"{a.name} {a.grid}\n" for a in expert))
    (root / "bad.txt").write_text("broken not-a-grid\n")
    (root / "nonutf.txt").write_bytes(b"caf\xe9 " + expert[0].grid.encode() + b"\n")
    (root / "prompts").mkdir()
    return {
        "root": root,
        "good": str(root / "good.txt"),
        "good_count": len(expert),
        "bad": str(root / "bad.txt"),
        "nonutf": str(root / "nonutf.txt"),
        "missing": str(root / "missing.txt"),
        "folder": str(root / "prompts"),
    }


# Generation ----------------------------------------------------------------------------------
# Most drawn values are valid, so that whole campaigns are often valid too and the test sees
# both sides; every value is hostile now and then.
def _mostly(draw, valid, hostile):
    return draw(valid if draw(st.integers(0, 19)) < 17 else hostile)


def _counts(low: int, high: int):
    """Integers around a documented range, far outside it, and values of other types."""
    return st.one_of(
        st.integers(low - 2, min(high + 2, low + 12)),
        st.sampled_from([high, high + 1, 2**63, 2**64 + 7, -(2**70), 10**18]),
        st.sampled_from([True, 2.0, 2.5, "3", [], {"a": 1}]),
    )


def _valid_count(low: int, high: int):
    return st.integers(low, min(high, low + 3))


def _teachers(files):
    return st.sampled_from(
        [
            *sorted(OFFLINE), *sorted(LLM), "manual", "nosuch", "expert:x", "", "file",
            "procedural:zzz", "procedural:w_gap=2", "procedural:w_gap=abc",
            f"file:{files['good']}", f"file:{files['bad']}", f"file:{files['missing']}",
            f"file:{files['nonutf']}", f"file:{files['folder']}", f"replay:{files['missing']}",
            f"replay:{files['folder']}",
        ]
    )  # fmt: skip


@st.composite
def methods(draw, files):
    good_teachers = st.sampled_from([*sorted(OFFLINE), *sorted(LLM), f"file:{files['good']}"])
    teacher = _mostly(draw, good_teachers, _teachers(files))
    names = st.sampled_from(["a", "b", "expert", "m_1", "z9"])
    method = {"name": _mostly(draw, names, st.sampled_from(["Bad name", "-x", "", "é"]))}
    method["teacher"] = teacher
    if draw(st.booleans()):
        method["provider"] = _mostly(
            draw, st.sampled_from(["openai", "anthropic"]), st.sampled_from(["nosuch", 3])
        )
    if teacher in LLM or draw(st.booleans()):
        method["model"] = _mostly(draw, st.just("fake-model"), st.sampled_from(["", 7]))
    if draw(st.integers(0, 4)) == 4:
        method["prompt"] = draw(st.sampled_from(["paper", "guided", "bogus", files["folder"]]))
    if draw(st.integers(0, 3)) == 3:
        method["feedback"] = draw(st.sampled_from(["n", "np", "npb", "x"]))
    if draw(st.booleans()):
        field = _mostly(draw, st.sampled_from(list(INT_FIELDS)), st.just("nonsense"))
        value = _mostly(draw, st.integers(1, 6), st.sampled_from([-3, 0, 11, 120, 2**64]))
        method["overrides"] = {field: value}
    if draw(st.integers(0, 9)) == 9:
        method[draw(st.sampled_from(["colour", "seed"]))] = 1
    return method


@st.composite
def campaign_data(draw, files):
    plain = st.text(st.characters(min_codepoint=32, max_codepoint=0x2FFF), max_size=12)
    name = _mostly(draw, plain, st.one_of(hostile_text, st.integers()))
    settings = {"name": name}
    for key, (low, high) in (("repetitions", (1, 1000)), ("stages", (1, 100))):
        if draw(st.booleans()):
            settings[key] = _mostly(draw, _valid_count(low, high), _counts(low, high))
    if draw(st.booleans()):
        settings["evaluations"] = _mostly(draw, _valid_count(1, 50), _counts(1, MAX_EVALUATIONS))
    source = _mostly(draw, st.sampled_from(["seed", "seeds"]), st.sampled_from(["both", "none"]))
    if source in ("seed", "both"):
        settings["seed"] = _mostly(draw, st.integers(0, MAX_SEED), _counts(0, MAX_SEED))
    if source in ("seeds", "both"):
        n = settings.get("repetitions", 10)
        n = n if isinstance(n, int) and not isinstance(n, bool) and 0 <= n <= 12 else 3
        pool = st.one_of(st.integers(0, 10**6), st.sampled_from([-1, MAX_SEED, 2**63, 2**80]))
        size = _mostly(draw, st.just(n), st.sampled_from([max(n - 1, 0), n + 1]))
        settings["seeds"] = draw(st.lists(pool, min_size=size, max_size=size))
    if draw(st.booleans()):
        settings["test_arenas"] = _mostly(
            draw,
            st.sampled_from(["builtin:test", "builtin:classic", files["good"]]),
            st.sampled_from(
                ["builtin:expert", "builtin:nosuch", files["bad"], files["missing"],
                 files["nonutf"], files["folder"], ""]
            ),
        )  # fmt: skip
    if draw(st.integers(0, 9)) == 9:
        settings["unknown_key"] = 1
    size = _mostly(draw, st.integers(1, 3), st.just(0))
    data = {
        "campaign": settings,
        "methods": draw(st.lists(methods(files), min_size=size, max_size=size)),
    }
    if draw(st.booleans()):
        good = st.sampled_from(["paper", "equal-episodes", 5])
        data["batch"] = {"evaluations": _mostly(draw, good, st.sampled_from([0, -1, "x"]))}
    if draw(st.integers(0, 4)) == 4:
        data["defaults"] = {"repair_tries": draw(st.integers(-1, 12))}
    return data


@st.composite
def campaign_texts(draw, files):
    """A campaign's TOML text, intact or damaged the ways editors damage files."""
    text = document(draw(campaign_data(files)))
    raw = text.encode("utf-8", "surrogatepass")
    damage = draw(st.sampled_from(["none"] * 12 + ["cut", "byte", "bom", "deep", "dup"]))
    if damage == "cut":
        raw = raw[: draw(st.integers(0, len(raw)))]
    elif damage == "byte":
        at = draw(st.integers(0, len(raw)))
        raw = raw[:at] + draw(st.sampled_from([b"\xe9", b"\xff\xfe", b"\x00", b"\r"])) + raw[at:]
    elif damage == "bom":
        raw = b"\xef\xbb\xbf" + raw
    elif damage == "deep":
        depth = draw(st.sampled_from([5, 17, 400, 5000]))
        raw += b"[defaults]\nx = " + b"{a = " * depth + b"1" + b"}" * depth + b"\n"
    elif damage == "dup":
        raw += b'[campaign]\nname = "again"\n'
    return raw


# The independent validator ---------------------------------------------------------------------
def _count_ok(value, low: int, high: int | None) -> bool:
    if not isinstance(value, int) or isinstance(value, bool):
        return False
    return low <= value and (high is None or value <= high)


def _arena_set_ok(spec, files) -> bool:
    return spec in ("builtin:test", "builtin:expert", "builtin:classic", files["good"])


def _teacher_ok(method: dict, stages: int, files) -> bool:
    teacher = method["teacher"]
    if not isinstance(teacher, str):
        return False
    if teacher not in LLM and {"provider", "model"} & set(method):
        return False  # provider settings apply to the teachers that call a model (issue 25)
    if teacher in OFFLINE or teacher in ("manual", "procedural:w_gap=2"):
        return True
    if teacher in LLM:
        provider = method.get("provider", "anthropic")
        model = method.get("model")
        return provider in ("openai", "anthropic") and isinstance(model, str) and model != ""
    if teacher == f"file:{files['good']}":
        return stages <= files["good_count"]
    return False


def campaign_ok(data, files) -> bool:
    """Whether a parsed campaign is valid by the documented rules."""
    if not isinstance(data, dict) or set(data) - {"campaign", "batch", "defaults", "methods"}:
        return False
    c, ms = data.get("campaign"), data.get("methods")
    if not isinstance(c, dict) or set(c) - CAMPAIGN_KEYS or not isinstance(c.get("name"), str):
        return False
    if not isinstance(c.get("description", ""), str):
        return False
    reps, stages = c.get("repetitions", 10), c.get("stages", 8)
    if not (_count_ok(reps, 1, 1000) and _count_ok(stages, 1, 100)):
        return False
    if not _count_ok(c.get("evaluations", 10_000), 1, MAX_EVALUATIONS):
        return False
    if ("seed" in c) == ("seeds" in c):
        return False
    if "seed" in c and not _count_ok(c["seed"], 0, MAX_SEED):
        return False
    if "seeds" in c:
        seeds = c["seeds"]
        if not isinstance(seeds, list) or len(seeds) != reps or len(set(seeds)) != len(seeds):
            return False
        if not all(_count_ok(s, 0, MAX_SEED) for s in seeds):
            return False
    if "test_arenas" in c and not _arena_set_ok(c["test_arenas"], files):
        return False
    batch = data.get("batch", {})
    if not isinstance(batch, dict) or set(batch) - {"enabled", "evaluations"}:
        return False
    b = batch.get("evaluations", "equal-episodes")
    if b not in ("paper", "equal-episodes") and not _count_ok(b, 1, MAX_BATCH_EVALUATIONS):
        return False
    defaults = data.get("defaults", {})
    if not isinstance(defaults, dict) or not _overrides_ok(defaults):
        return False
    if not isinstance(ms, list) or not ms:
        return False
    names = []
    for m in ms:
        if not isinstance(m, dict) or set(m) - METHOD_KEYS or "teacher" not in m:
            return False
        if not isinstance(m.get("name"), str) or not NAME.match(m["name"]):
            return False
        names.append(m["name"])
        overrides = m.get("overrides", {})
        if not _overrides_ok(overrides) or not _overrides_ok({**defaults, **overrides}):
            return False
        run_stages = {**defaults, **overrides}.get("stages", stages)
        if not _teacher_ok(m, run_stages, files):
            return False
        if m.get("feedback", "npb") not in ("n", "np", "npb", "nv", "npv", "npbv"):
            return False
        for key in ("provider", "model"):
            if key in m and not isinstance(m[key], str):
                return False
            # Provider settings belong to the teachers that call a model (issue 28, item 18).
            if key in m and m["teacher"].split(":", 1)[0] not in LLM:
                return False
        if "prompt" in m:
            base = m["teacher"].split(":", 1)[0]
            if base not in PROMPTED or m["prompt"] not in ("paper", "guided", files["folder"]):
                return False
    return len(set(names)) == len(names)


def _overrides_ok(overrides: dict) -> bool:
    for key, value in overrides.items():
        if key not in INT_FIELDS:
            return False
        low, high = INT_FIELDS[key]
        if not _count_ok(value, low, high):
            return False
    return True


# The tests ---------------------------------------------------------------------------------------
@fuzz_settings(QUICK)
@given(data=st.data())
def test_a_campaign_file_loads_exactly_when_the_independent_validator_accepts_it(data, files):
    raw = data.draw(campaign_texts(files))
    path = files["root"] / "campaign.toml"
    path.write_bytes(raw)
    with checked("fuzz.campaigns"):
        try:
            parsed = tomllib.loads(raw.decode("utf-8-sig"))
        except (UnicodeDecodeError, tomllib.TOMLDecodeError, RecursionError):
            parsed = None
        valid = parsed is not None and _depth(parsed) <= 16 and campaign_ok(parsed, files)
        try:
            campaign = load_campaign(path)
        except CampaignError as exc:
            assert not valid, f"a valid campaign was rejected: {exc}"
            text = str(exc)
            assert text.startswith(str(path)), "the message must name the file"
            assert len(text.splitlines()) <= 50, "the listing must stay short"
        else:
            assert valid, f"an invalid campaign was accepted: {parsed}"
            count("fuzz.campaigns", accepted=1)
            assert len(campaign.campaign.rep_seeds()) == campaign.campaign.repetitions


def _depth(value) -> int:
    if isinstance(value, dict):
        return 1 + max((_depth(v) for v in value.values()), default=0)
    if isinstance(value, list):
        return 1 + max((_depth(v) for v in value), default=0)
    return 0


def run_config_ok(data) -> bool:
    """Whether a run configuration is valid by ``RunConfig``'s documented rules (the subset of
    fields the generator draws)."""
    ranges = {
        "stages": (1, 100), "evaluations": (1, MAX_EVALUATIONS), "seed": (0, MAX_SEED),
        "repair_tries": (0, 10), "top_k": (1, None),
        "batch_evaluations": (1, MAX_BATCH_EVALUATIONS),
        "image_size": (640, 8192),
    }  # fmt: skip
    choices = {
        # None is what an offline teacher's run records (it is sent no feedback).
        "feedback": ("n", "np", "npb", "nv", "npv", "npbv", None),
        "administration": ("progressive", "batch"),
        "repair_fallback": ("repair", "stop"),
    }
    for key, value in data.items():
        if key in ranges:
            low, high = ranges[key]
            nullable = key in ("batch_evaluations", "image_size")
            if not (nullable and value is None) and not _count_ok(value, low, high):
                return False
        elif key in choices:
            if value not in choices[key]:
                return False
        elif key == "teacher":
            if not isinstance(value, str) or not value.strip():
                return False
        elif key in ("candidates", "prompt"):
            pass  # a teacher option since issue 25: the teacher validates it, not RunConfig
        elif key == "provider":  # a teacher option too, but a secret never reaches the record
            secret = {"api_key", "apikey", "key", "token", "secret", "password"}
            if isinstance(value, dict) and any(k.lower() in secret and v for k, v in value.items()):
                return False
        else:
            return False
    return True


_RUN_FIELDS = [
    "stages", "evaluations", "seed", "repair_tries", "top_k", "batch_evaluations", "candidates",
    "image_size", "feedback", "administration", "repair_fallback", "teacher", "prompt",
    "provider", "colour",
]  # fmt: skip
_run_values = st.one_of(
    st.integers(-5, 20_000),
    st.sampled_from([2**63, 2**64 + 3, -(2**80), 640, 8192, 8193, None]),
    st.sampled_from(
        [
            "n",
            "np",
            "npb",
            "npbv",
            "v",
            "vn",
            "batch",
            "stop",
            "repair",
            "progressive",
            "",
            "  ",
            "x",
        ]
    ),
    st.sampled_from([{"provider": "openai"}, {"api_key": "sk-1"}, {"Token": ""}, [], "p"]),
)


_valid_run_values = {
    "stages": st.integers(1, 100), "evaluations": st.integers(1, 10**6),
    "seed": st.integers(0, 2**64), "repair_tries": st.integers(0, 10),
    "top_k": st.integers(1, 50), "batch_evaluations": st.integers(1, 10**6),
    "candidates": st.integers(2, 16), "image_size": st.integers(640, 8192),
    "feedback": st.sampled_from(["n", "np", "npb", "nv", "npv", "npbv", None]),
    "administration": st.sampled_from(["progressive", "batch"]),
    "repair_fallback": st.sampled_from(["repair", "stop"]), "teacher": st.just("expert"),
    "prompt": st.just("paper"), "provider": st.just({"provider": "openai"}), "colour": _run_values,
}  # fmt: skip


@st.composite
def run_configs(draw) -> dict:
    keys = draw(st.lists(st.sampled_from(_RUN_FIELDS), unique=True, max_size=6))
    return {k: _mostly(draw, _valid_run_values[k], _run_values) for k in keys}


@fuzz_settings(QUICK)
@given(run_configs())
def test_a_run_config_validates_exactly_when_the_independent_validator_accepts_it(data):
    with checked("fuzz.run_config"):
        try:
            config = RunConfig.model_validate(data)
        except ValidationError:
            assert not run_config_ok(data), f"a valid run config was rejected: {data}"
        else:
            assert run_config_ok(data), f"an invalid run config was accepted: {data}"
            count("fuzz.run_config", accepted=1)
            assert RunConfig.model_validate_json(config.model_dump_json()) == config
