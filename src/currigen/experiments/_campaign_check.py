"""Up-front checks of a campaign file: everything that could only fail later, inside every run.

:func:`read_campaign_toml` reads the file defensively (size, UTF-8 with the line of a bad byte,
TOML syntax, nesting depth), and :func:`run_problems` resolves what the schema alone cannot:
every teacher spec, the ``file:`` and ``replay:`` recordings it names, the domain with its
test cases and optimizer options, the provider and model of every LLM method, and each
method's full ``RunConfig``. Problems are collected, not raised one by one, so the user fixes
the whole file in one pass; :func:`listing` turns them into one message.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import ValidationError

if TYPE_CHECKING:
    from currigen.experiments._campaign import Campaign, MethodSpec

#: A campaign file is a few kilobytes; anything this large is not one.
MAX_FILE_BYTES = 4 * 1024 * 1024
#: Tables and arrays nested deeper than this are a mistake (and would trip recursion limits
#: in whatever later reads or writes them).
MAX_DEPTH = 16
#: Lines of a problem listing before the rest is summarised.
MAX_LISTED = 40


def listing(source: str | Path, problems: list[str], *, what: str = "invalid campaign file") -> str:
    """``source: what (N problems)`` and one indented line per problem, capped."""
    many = len(problems) != 1
    count = f"{len(problems)} problem{'s' if many else ''}"
    lines = [f"{source}: {what} ({count}); fix {'them' if many else 'it'} and run again"]
    for problem in problems[:MAX_LISTED]:
        first, *rest = problem.splitlines() or [""]
        lines.append(f"  {first}")
        lines.extend(f"    {line.strip()}" for line in rest[:5])
        if len(rest) > 5:
            lines.append(f"    ... and {len(rest) - 5} more lines")
    if len(problems) > MAX_LISTED:
        lines.append(f"  ... and {len(problems) - MAX_LISTED} more problems")
    return "\n".join(lines)


def _deepest(value: Any, path: tuple[str, ...] = ()) -> tuple[int, tuple[str, ...]]:
    """Depth of the deepest table or array in ``value`` and where it is (iterative)."""
    best = (0, path)
    stack = [(value, path, 0)]
    while stack:
        node, where, depth = stack.pop()
        if isinstance(node, dict):
            items = [(str(k), v) for k, v in node.items()]
        elif isinstance(node, list):
            items = [(f"[{i}]", v) for i, v in enumerate(node)]
        else:
            continue
        if depth + 1 > best[0]:
            best = (depth + 1, where)
        if depth + 1 > MAX_DEPTH:
            break  # deep enough to report; no need to walk further
        stack.extend((v, (*where, k), depth + 1) for k, v in items)
    return best


def field_path(parts: Iterable[Any]) -> str:
    """``("methods", 2, "teacher")`` -> ``methods[2].teacher``."""
    out = ""
    for part in parts:
        if isinstance(part, int) or (isinstance(part, str) and part.startswith("[")):
            out += part if isinstance(part, str) else f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "(top level)"


def read_campaign_toml(path: Path) -> dict[str, Any]:
    """The parsed TOML of a campaign file.

    Raises:
        CampaignError: missing or unreadable file, too large, not UTF-8 (naming the line), not
            TOML (tomllib names line and column), or nested deeper than :data:`MAX_DEPTH`.
    """
    from currigen.experiments._campaign import CampaignError

    try:
        if path.is_dir():
            raise CampaignError(f"{path} is a folder; pass the campaign's .toml file")
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise CampaignError(
                f"{path}: {size / 1e6:.1f} MB is far too large for a campaign file (at most "
                f"{MAX_FILE_BYTES // 2**20} MB); is it the right file?"
            )
        raw = path.read_bytes()
    except FileNotFoundError:
        raise CampaignError(f"{path}: campaign file not found") from None
    except OSError as exc:
        raise CampaignError(f"{path}: cannot read the campaign file ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise CampaignError(
            f"{path}: line {line}: byte 0x{raw[exc.start]:02x} is not UTF-8; save the file "
            "as UTF-8 text"
        ) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise CampaignError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:
        raise CampaignError(
            f"{path}: tables or arrays are nested too deeply to read (at most {MAX_DEPTH} "
            "levels make sense); flatten them"
        ) from None
    depth, where = _deepest(data)
    if depth > MAX_DEPTH:
        raise CampaignError(
            f"{path}: {field_path(where)}: tables or arrays nested more than {MAX_DEPTH} "
            "levels deep; flatten them"
        )
    return data


def schema_problems(error: ValidationError) -> list[str]:
    """One line per pydantic error: ``field.path: message``."""
    return [f"{field_path(e['loc'])}: {e['msg']}" for e in error.errors()]


def error_locations(error: ValidationError) -> list[tuple]:
    """Where each error of ``error`` is, as a path of keys and indices."""
    return [tuple(p for p in e["loc"] if isinstance(p, int | str)) for e in error.errors()]


def pruned(data: Any, error: ValidationError) -> Any | None:
    """A copy of ``data`` without the fields ``error`` faults, so that the rest can be checked
    too; None when nothing more can be taken out.

    A bad field goes (its default takes over); a missing one takes its list entry with it
    (a method without a teacher); a whole-table fault of ``[campaign]`` (its seed source) is
    mended: as many repetitions as seeds, or one base seed. The copy is only ever validated,
    never run.
    """
    import copy

    out = copy.deepcopy(data)
    changed = False
    drops: list[tuple] = []
    for loc in error_locations(error):
        if loc == ("campaign",) and isinstance(out.get("campaign"), dict):
            table = out["campaign"]
            seeds = table.get("seeds")
            if isinstance(seeds, list) and seeds and "seed" not in table:
                table["repetitions"] = len(seeds)  # so the seeds themselves are still checked
            else:
                table.pop("seeds", None)
                table["seed"] = 0
            changed = True
            continue
        drops.append(loc)
    # Deepest first, and list entries from the back, so earlier indices stay valid.
    for loc in sorted(drops, key=lambda loc: (len(loc), [str(p) for p in loc]), reverse=True):
        changed |= _drop(out, loc)
    return out if changed else None


def _drop(data: Any, loc: tuple) -> bool:
    """Remove ``loc`` from ``data``; a missing key removes the list entry holding it."""
    parent, key, node = None, None, data
    for part in loc:
        inside = (isinstance(node, dict) and part in node) or (
            isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node)
        )
        if not inside:  # a missing field: its entry goes (a method without a teacher)
            if isinstance(parent, list):
                del parent[key]
                return True
            return False
        parent, key, node = node, part, node[part]
    if parent is None:
        return False
    del parent[key]
    return True


def _exception_text(exc: BaseException) -> str:
    return str(exc) or type(exc).__name__


def _method_problems(m: MethodSpec, where: str, stages: int) -> tuple[list[str], bool]:
    """The teacher spec, its argument and the provider settings of one method, and whether the
    spec names a registered teacher at all."""
    from currigen.curriculum import TeacherError
    from currigen.teachers import check_spec

    try:
        plugin = check_spec(m.teacher)
    except TeacherError as exc:
        return [f"{where}.teacher: {exc}"], False
    problems = _llm_fields_of_an_offline_teacher(m, where, plugin)
    problems += _argument_problems(plugin, m.teacher, f"{where}.teacher", stages)
    settings = m.provider_settings()
    if settings is not None and plugin.uses_llm:
        problems += _provider_problems(settings, where)
    return problems, True


#: Method fields that only a teacher calling a language model reads.
_LLM_FIELDS = ("provider", "model", "base_url", "api_key_env", "provider_options")


def _llm_fields_of_an_offline_teacher(m: MethodSpec, where: str, plugin: Any) -> list[str]:
    """Provider settings on a teacher that calls no model would be silently ignored, and a
    typo in them (``provider = ""``, a file path) never noticed: refuse them."""
    if plugin.uses_llm:
        return []
    given = [f for f in _LLM_FIELDS if getattr(m, f) not in (None, {})]
    return [
        f"{where}.{f}: the {m.teacher!r} teacher calls no language model, so it takes no {f}; "
        "remove it (or use an LLM teacher: llm, llm-static, hybrid)"
        for f in given
    ]


def _run_config_field(campaign: Campaign, m: MethodSpec, where: str, loc: tuple) -> str:
    """Where a bad ``RunConfig`` field was written: the method's ``overrides``, the
    ``[defaults]`` table, or (a field the campaign sets) the method itself."""
    key = loc[0] if loc else None
    if key in m.overrides:
        return f"{where}.overrides.{field_path(loc)}"
    if key in campaign.defaults:
        return f"defaults.{field_path(loc)}"
    return f"{where}: run config {field_path(loc)}"


def _provider_problems(settings: dict[str, Any], where: str) -> list[str]:
    """The provider settings' problems, each under the method field that gave the setting."""
    from currigen.llm import ProviderSettings

    problems = []
    try:
        ProviderSettings.model_validate(settings)
    except ValidationError as exc:
        for e in exc.errors():
            loc = [p for p in e["loc"] if p != "__root__"]
            field = ".".join(str(p) for p in loc)
            label = field if field in ("provider", "model") else f"provider_options.{field}"
            if not field:
                label = "provider"
            message = e["msg"].removeprefix("Value error, ")
            problems.append(f"{where}.{label}: {message}")
    except (TypeError, ValueError) as exc:
        problems.append(f"{where}.provider: {_exception_text(exc)}")
    return problems


def _argument_problems(plugin: Any, spec: str, where: str, stages: int) -> list[str]:
    """What is wrong with the spec's argument: the teacher's own ``check`` says, or, for an
    offline teacher without one, building it does."""
    from currigen.curriculum import TeacherError
    from currigen.teachers import check_argument, split_spec

    argument = split_spec(spec)[1]
    if argument is None:
        return []
    if plugin.check is not None:
        try:
            check_argument(spec)
        except (TeacherError, ValueError, OSError) as exc:
            return [f"{where}: {_exception_text(exc)}"]
        return []
    if plugin.path_argument or plugin.uses_llm or plugin.asks_a_person:
        return []  # the teacher's to check when it starts
    return _build_problems(spec, where, stages)


def _options_problems(config: Any, where: str, *, skip: tuple[str, ...] = ()) -> list[str]:
    """Options the run's teacher does not take (the teacher validates them itself)."""
    from currigen.teachers import TeacherOptionError, teacher_options

    given = {k: v for k, v in config.teacher_options.items() if k not in skip}
    try:
        teacher_options(config.teacher, given)
    except TeacherOptionError as exc:
        return [f"{where}: {exc}"]
    return []


def _build_problems(spec: str, where: str, stages: int) -> list[str]:
    """Build an offline teacher whose spec has an argument, which only its factory can judge;
    offline teachers are cheap to build and touch nothing."""
    from currigen.curriculum import TeacherError, TeacherOptions
    from currigen.teachers import make_teacher

    try:
        make_teacher(spec, TeacherOptions(feedback="n", n_stages=stages, seed=0))
    except (TeacherError, ValueError, TypeError, KeyError) as exc:
        return [f"{where}: {_exception_text(exc)}"]
    return []


def _case_problems(domain: Any, spec: str, where: str, *, need: int = 0) -> list[str]:
    """Whether the domain can load the case spec (and it holds ``need`` cases)."""
    try:
        cases = domain.load_cases(spec)
    except (OSError, ValueError, KeyError, UnicodeDecodeError) as exc:
        return [f"{where}: {_exception_text(exc)}"]
    if len(cases) < need:
        return [
            f"{where}: {spec} holds {len(cases)} cases but the runs have {need} stages; add "
            "cases or lower stages"
        ]
    if not cases:
        return [f"{where}: {spec} holds no cases"]
    return []


def run_problems(campaign: Campaign, source: str | Path) -> list[str]:
    """Everything wrong with the runs ``campaign`` would start, one line per problem."""
    from currigen.curriculum import RunConfig

    problems: list[str] = []
    seeds = campaign.campaign.rep_seeds()
    repeated = sorted({s for s in seeds if seeds.count(s) > 1})
    if repeated:
        problems.append(
            f"campaign.seeds: {', '.join(map(str, repeated[:5]))} repeated; repetitions with "
            "one seed are the same run, give each its own seed"
        )
    if campaign.defaults:
        # A bad default is a mistake in the file even where every method overrides it.
        try:
            RunConfig.model_validate(campaign.defaults)
        except ValidationError as exc:
            problems += [f"defaults: {p}" for p in schema_problems(exc)]
    plugins: dict[tuple, Any] = {}
    for i, m in enumerate(campaign.methods):
        where = f"method {m.name!r} (methods[{i}])"
        teacher_problems, known = _method_problems(m, where, campaign.campaign.stages)
        problems += teacher_problems
        if not known:
            continue  # without a teacher there is no run config to check
        try:
            config = RunConfig.model_validate(campaign.run_config(m, seeds[0]))
        except ValidationError as exc:
            problems += [
                f"{_run_config_field(campaign, m, where, loc)}: {e['msg']}"
                for loc, e in zip(error_locations(exc), exc.errors(), strict=True)
            ]
            continue
        except (TypeError, ValueError) as exc:
            problems.append(f"{where}: run config: {_exception_text(exc)}")
            continue
        test_field = _test_cases_field(campaign, m, where)
        key = (config.domain, repr(config.test_cases), repr(sorted(config.optimizer.items())))
        if key not in plugins:
            plugins[key] = _plugin_or_problems(config, test_field, where)
        # Provider problems are listed above, under the fields that gave them.
        skip = ("provider",) if m.provider_settings() is not None else ()
        problems += _options_problems(config, f"{where}.teacher_options", skip=skip)
        plugin, found = plugins[key]
        problems += [p for p in found if p not in problems]
        if plugin is not None and not teacher_problems:
            problems += _cases_argument_problems(plugin, config, f"{where}.teacher")
    return problems


def _cases_argument_problems(plugin: Any, config: Any, where: str) -> list[str]:
    """Whether the domain loads the cases that the teacher's argument names (``file:``), and
    enough of them, for a teacher whose argument is cases."""
    from currigen.teachers import check_spec, split_spec

    argument = split_spec(config.teacher)[1]
    if not argument or not check_spec(config.teacher).cases_argument:
        return []
    return _case_problems(plugin.domain, argument, where, need=config.stages)


def _test_cases_field(campaign: Campaign, m: MethodSpec, where: str) -> str:
    """Where a run's test cases come from: the method, the defaults or the campaign table."""
    for table, label in ((m.overrides, where), (campaign.defaults, "defaults")):
        if "test_cases" in table or "test_arenas" in table:
            return f"{label}.test_cases"
    return "campaign.test_arenas"


def _plugin_or_problems(config: Any, test_field: str, where: str) -> tuple[Any, list[str]]:
    """The domain plug-in of ``config`` (building it loads the test cases and checks the
    optimizer options) and the problems found. When only the test cases are at fault, the
    plug-in is built with the domain's own default test set, so that the optimizer options
    and the teacher's case file are still checked."""
    from currigen.curriculum import CaseSetError
    from currigen.domains import make_plugin

    unreadable = (OSError, UnicodeDecodeError, CaseSetError)
    try:
        return make_plugin(config.domain, config.test_cases, config.optimizer), []
    except unreadable as exc:
        problems = [f"{test_field}: {_exception_text(exc)}"]
    except (ValueError, KeyError, TypeError) as exc:
        return None, [f"{where}: {_exception_text(exc)}"]
    try:
        return make_plugin(config.domain, options=config.optimizer), problems
    except (ValueError, KeyError, TypeError, OSError) as exc:
        return None, [*problems, f"{where}: {_exception_text(exc)}"]


def run_config_problems(
    config: Any, *, teacher_field: str = "--teacher", tests_field: str = "--test-arenas"
) -> list[str]:
    """What would stop one run right after it starts: its teacher spec, the files it names and
    the teacher's options, the domain with its test cases and optimizer options (``currigen
    run`` checks these before it creates the run directory)."""
    from currigen.curriculum import TeacherError
    from currigen.teachers import check_spec

    try:
        entry = check_spec(config.teacher)
    except TeacherError as exc:
        return [f"{teacher_field}: {exc}"]
    problems = _argument_problems(entry, config.teacher, teacher_field, config.stages)
    problems += _options_problems(config, f"{teacher_field} options")
    plugin, found = _plugin_or_problems(config, tests_field, "--domain/optimizer")
    problems += found
    if plugin is not None and not problems:
        problems += _cases_argument_problems(plugin, config, teacher_field)
    return problems
