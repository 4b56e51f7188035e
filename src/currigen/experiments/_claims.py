"""The paper's claims, checked against a campaign's own runs (``claims = "paper"``).

The paper draws six conclusions from its RQ1 and RQ2 runs. For every one that the campaign's
methods can test, :func:`paper_claims` gives the claim in one line, our measurement and our
verdict, with the same machinery as every other comparison (``_effects``):

* **holds**: the data show it (a difference: Holm-corrected p < 0.05 with the interval on the
  claimed side; an equivalence or a paper value: the 90 % interval inside ±margin);
* **fails**: the data show the opposite (the difference goes the other way, or a value's 95 %
  interval excludes the paper's);
* **not shown**: neither (more repetitions may settle it; ``campaign --plan``);
* **untested**: a method the claim needs did not run; the row says what it needs (usually an
  API key for the LLM teachers).

Methods play the paper's roles by their teacher, not their name: N, N+P and N+P+B are ``llm``
with feedback ``n``, ``np``, ``npb``; Static is ``llm-static``; Random ``random``; Expert
``expert``. A method's ``role`` setting overrides this (a curriculum replayed from a file has
no role of its own). A campaign whose methods run under several semantics profiles gets the
claims once per profile, each checked on that profile's methods only, as its statistics are.
"Across stages" compares the final stage with the first, run by run (paired by seed),
Holm-corrected over the methods of the claim. All claims are about ``f(s*; C_test)``
(pooled over the test sets when there are several), except the archive-best value.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd
from scipy.stats import DegenerateDataWarning, bootstrap

from currigen.experiments._stats import batch_vs_progressive

ROLES = {
    "N": ("llm", "n"),
    "N+P": ("llm", "np"),
    "N+P+B": ("llm", "npb"),
    "Static": ("llm-static", None),
    "Random": ("random", None),
    "Expert": ("expert", None),
}
LLM_ROLES = ("N", "N+P", "N+P+B", "Static")
#: The paper's reported medians for N+P+B.
PAPER_NPB = {"f_test": 0.22, "archive_best_test": 0.13}


@dataclass(frozen=True)
class Claim:
    """One row of the section: the claim, what we measured, our verdict, what is missing."""

    claim: str
    measurement: str
    verdict: str
    needs: str = ""
    profile: str = ""


@dataclass
class _Evidence:
    """What the claims read: role -> method, final values by seed, the comparison tables."""

    roles: dict[str, str]
    missing: dict[str, str]
    comparisons: pd.DataFrame
    results: pd.DataFrame
    margin: float


def _role_of(method: Mapping) -> str | None:
    if method.get("role"):
        return str(method["role"])
    teacher = str(method.get("teacher", "")).split(":", 1)[0]
    for role, (name, feedback) in ROLES.items():
        if teacher == name and (feedback is None or method.get("feedback") == feedback):
            return role
    return None


def _roles(
    methods: Sequence[Mapping], ran: set[str], skipped: Mapping[str, str]
) -> tuple[dict[str, str], dict[str, str]]:
    """``(role -> method that ran, role -> why it is missing)``; the first method per role."""
    roles: dict[str, str] = {}
    missing: dict[str, str] = {}
    for m in methods:
        role = _role_of(m)
        if role is None or role in roles:
            continue
        if m["name"] in ran:
            roles[role] = m["name"]
            missing.pop(role, None)
        else:
            missing[role] = skipped.get(m["name"], "it has no complete run yet")
    for role in ROLES:
        if role not in roles and role not in missing:
            missing[role] = "no method of this role in the campaign"
    return roles, missing


def _needs(ev: _Evidence, roles: Sequence[str]) -> str:
    """What the missing ``roles`` need, roles of the same reason together."""
    by_reason: dict[str, list[str]] = {}
    for r in roles:
        if r in ev.missing:
            by_reason.setdefault(ev.missing[r], []).append(r)
    return "; ".join(f"{', '.join(rs)}: {why}" for why, rs in by_reason.items())


def _partly(verdict: str, ev: _Evidence, roles: Sequence[str]) -> str:
    """``verdict``, marked when some of the claim's methods did not run."""
    tested = verdict != "untested"
    return f"{verdict} (partly untested)" if tested and _needs(ev, roles) else verdict


def _pair(ev: _Evidence, a: str, b: str, kind: str = "pairwise") -> dict | None:
    """The f_test comparison of ``a`` against ``b`` (turned around when stored the other way)."""
    c = ev.comparisons
    if c.empty:
        return None
    pooled = c[
        (c["measure"] == "f_test") & c["test_set"].isin(["", "pooled"]) & (c["kind"] == kind)
    ]
    for x, y, flip in ((a, b, False), (b, a, True)):
        other = f"{y} (batch)" if kind == "batch" else y
        row = pooled[(pooled["method_a"] == x) & (pooled["method_b"] == other)]
        if len(row):
            r = row.iloc[0]
            verdict = str(r["verdict"])
            if flip:
                verdict = {"better": "worse", "worse": "better"}.get(verdict, verdict)
            sign = -1.0 if flip else 1.0
            lo, hi = sign * float(r["ci_low"]), sign * float(r["ci_high"])
            return {"verdict": verdict, "diff": sign * float(r["diff"]), "ci": sorted((lo, hi))}
    return None


def _text(role: str, other: str, found: dict) -> str:
    low, high = found["ci"]
    return f"{role} vs {other}: {found['verdict']}, {found['diff']:+.3f} [{low:+.3f}, {high:+.3f}]"


def _combine(verdicts: list[str], want: str) -> str:
    """All must be ``want`` to hold; any decisive other verdict fails it; else not shown."""
    if not verdicts:
        return "untested"
    if all(v == want for v in verdicts):
        return "holds"
    if any(v not in (want, "inconclusive") for v in verdicts):
        return "fails"
    return "not shown"


def _against(
    ev: _Evidence, claim: str, roles: Sequence[str], other: str, want: str, kind: str = "pairwise"
) -> Claim:
    if other not in ev.roles:
        return Claim(claim, "-", "untested", _needs(ev, [other, *roles]))
    found = {r: _pair(ev, ev.roles[r], ev.roles[other], kind) for r in roles if r in ev.roles}
    found = {r: f for r, f in found.items() if f is not None}
    text = "; ".join(_text(r, other, f) for r, f in found.items()) or "-"
    verdict = _partly(_combine([f["verdict"] for f in found.values()], want), ev, roles)
    return Claim(claim, text, verdict, _needs(ev, roles))


def _by_seed(rows: pd.DataFrame, metric: str) -> pd.Series:
    rows = rows[["seed", metric]].dropna()
    return pd.Series(rows[metric].to_numpy(dtype=float), index=rows["seed"].to_numpy())


def _stage_change(ev: _Evidence, roles: Sequence[str]) -> pd.DataFrame:
    """Per role, the final stage against the first (``diff = final - first``), Holm over them."""
    done = ev.results[(ev.results["variant"] == "progressive")]
    done = done[done["status"] == "complete"]
    final, first = {}, {}
    for role in roles:
        runs = done[done["method"] == ev.roles[role]]
        if runs.empty:
            continue
        last = runs.groupby("rep")["stage"].transform("max")
        final[role] = _by_seed(runs[runs["stage"] == last], "f_test")
        first[role] = _by_seed(runs[runs["stage"] == 1], "f_test")
    if not final:
        return pd.DataFrame()
    return batch_vs_progressive(final, first, margin=ev.margin)


def _stage_claim(ev: _Evidence, claim: str, roles: Sequence[str], want: Sequence[str]) -> Claim:
    present = [r for r in roles if r in ev.roles]
    table = _stage_change(ev, present)
    if table.empty:
        return Claim(claim, "-", "untested", _needs(ev, roles))
    parts, verdicts = [], []
    for r in table.itertuples():
        parts.append(
            f"{r.method}: final - first {r.diff:+.3f} [{r.ci_low:+.3f}, {r.ci_high:+.3f}], "
            f"{r.verdict}"
        )
        verdicts.append(r.verdict)
    if all(v in want for v in verdicts):
        verdict = "holds"
    elif any(v not in (*want, "inconclusive") for v in verdicts):
        verdict = "fails"
    else:
        verdict = "not shown"
    return Claim(claim, "; ".join(parts), _partly(verdict, ev, roles), _needs(ev, roles))


def _value_claim(ev: _Evidence) -> Claim:
    claim = "the N+P+B median f(s*; C_test) is about 0.22 and its archive-best about 0.13"
    if "N+P+B" not in ev.roles:
        return Claim(claim, "-", "untested", _needs(ev, ["N+P+B"]))
    done = ev.results[
        (ev.results["variant"] == "progressive") & (ev.results["status"] == "complete")
    ]
    runs = done[done["method"] == ev.roles["N+P+B"]]
    runs = runs[runs["stage"] == runs.groupby("rep")["stage"].transform("max")]
    parts, verdicts = [], []
    for metric, paper in PAPER_NPB.items():
        x = runs[metric].dropna().to_numpy(dtype=float)
        if len(x) < 3:
            return Claim(claim, f"{len(x)} complete run(s)", "not shown", "3 or more runs")
        ci95, ci90 = _median_intervals(x)
        equivalent = paper - ev.margin < ci90[0] and ci90[1] < paper + ev.margin
        differs = not ci95[0] <= paper <= ci95[1]
        verdicts.append("holds" if equivalent else "fails" if differs else "not shown")
        parts.append(
            f"{metric}: median {np.median(x):.3f} [{ci95[0]:.3f}, {ci95[1]:.3f}] against {paper}"
        )
    if "fails" in verdicts:
        verdict = "fails"
    else:
        verdict = "holds" if set(verdicts) == {"holds"} else "not shown"
    return Claim(claim, "; ".join(parts), verdict)


def _median_intervals(x: np.ndarray) -> tuple[tuple[float, float], tuple[float, float]]:
    """95 % and 90 % BCa intervals of the median of ``x``."""
    out = []
    for level in (0.95, 0.90):
        with warnings.catch_warnings():  # a degenerate distribution is handled below
            warnings.simplefilter("ignore", DegenerateDataWarning)
            res = bootstrap(
                (x,),
                np.median,
                confidence_level=level,
                method="BCa",
                n_resamples=9_999,
                random_state=np.random.default_rng(2027),
            )
        low, high = res.confidence_interval.low, res.confidence_interval.high
        if math.isnan(low):  # a degenerate distribution (e.g. all runs equal): the range
            low, high = x.min(), x.max()
        out.append((float(low), float(high)))
    return out[0], out[1]


def paper_claims(
    campaign: Mapping,
    state: Mapping,
    results: pd.DataFrame,
    comparisons: pd.DataFrame,
    *,
    margin: float,
) -> list[Claim]:
    """The six claims of the paper, checked on this campaign (module docstring).

    Args:
        campaign: ``campaign.json``.
        state: ``campaign_state.json`` (its ``skipped_methods`` say why a method is missing).
        results: The tidy results.
        comparisons: ``comparisons.csv``'s table.
        margin: The campaign's equivalence margin.

    Returns:
        The six claims, or six per profile (``Claim.profile`` set) when the campaign's
        methods ran under more than one.
    """
    methods = list(campaign.get("methods", []))
    groups = _profile_groups(campaign, results)
    if len(groups) <= 1:
        return _claims_of(methods, state, results, comparisons, margin)
    claims = []
    for profile, names in groups.items():
        own = [m for m in methods if m["name"] in names]
        rows = results[results["method"].isin(names)]
        within = comparisons
        if not comparisons.empty:
            within = comparisons[comparisons["method_a"].isin(names)]
        found = _claims_of(own, state, rows, within, margin)
        claims += [replace(c, profile=profile) for c in found]
    return claims


def _profile_groups(campaign: Mapping, results: pd.DataFrame) -> dict[str, list[str]]:
    """Method names by profile: the one their runs name, else the campaign file's."""
    from currigen.experiments._analysis import methods_by_profile

    default = str((campaign.get("campaign") or {}).get("profile") or "")
    methods = list(campaign.get("methods", []))
    declared = {m["name"]: str(m.get("profile") or default) for m in methods}
    return methods_by_profile(results, [m["name"] for m in methods], declared)


def _claims_of(
    methods: Sequence[Mapping],
    state: Mapping,
    results: pd.DataFrame,
    comparisons: pd.DataFrame,
    margin: float,
) -> list[Claim]:
    done = results[(results["status"] == "complete") & (results["variant"] == "progressive")]
    ran = set(done["method"])
    roles, missing = _roles(methods, ran, state.get("skipped_methods", {}))
    ev = _Evidence(roles, missing, comparisons, results, margin)
    llm = list(LLM_ROLES)
    return [
        _against(ev, "every LLM curriculum beats Random on test", llm, "Random", "better"),
        _stage_claim(
            ev,
            "Random does not improve on test across stages",
            ["Random"],
            want=("equivalent", "worse"),
        ),
        _against(
            ev, "N+P and N+P+B are equivalent to Expert", ["N+P", "N+P+B"], "Expert", "equivalent"
        ),
        _batch_claim(ev),
        _stage_claim(
            ev,
            "test f falls across stages for every method but Random",
            [r for r in ROLES if r != "Random"],
            want=("better",),
        ),
        _value_claim(ev),
    ]


def _batch_claim(ev: _Evidence) -> Claim:
    claim = "progressive administration beats batch for N+P and N+P+B"
    roles = ["N+P", "N+P+B"]
    if ev.comparisons.empty or not (ev.comparisons["kind"] == "batch").any():
        needs = [_needs(ev, roles), "the batch variant ([batch] in the campaign file)"]
        return Claim(claim, "-", "untested", "; ".join(n for n in needs if n))
    found = {}
    for r in roles:
        if r in ev.roles:
            f = _pair(ev, ev.roles[r], ev.roles[r], kind="batch")
            if f is not None:
                found[r] = f
    text = "; ".join(_text(r, "its batch", f) for r, f in found.items()) or "-"
    verdict = _partly(_combine([f["verdict"] for f in found.values()], "better"), ev, roles)
    return Claim(claim, text, verdict, _needs(ev, roles))


def claims_table(claims: Sequence[Claim]) -> pd.DataFrame:
    """The claims as a table (``claim, measurement, verdict, needs``), with a first column
    ``profile`` when they were checked profile by profile."""
    columns = ["claim", "measurement", "verdict", "needs"]
    if any(c.profile for c in claims):
        columns = ["profile", *columns]
    return pd.DataFrame([asdict(c) for c in claims], columns=columns)
