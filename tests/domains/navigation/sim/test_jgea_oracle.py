"""The jgea kernel against the authors' own simulator (issue 26, point 5; tests/data/oracle).

Every tree of ``trees.txt`` runs in every arena of ``arenas.json`` under both operator
variants, and each run is compared with the golden record: the fitness and its parts, the
blocked steps, every sampled pose and tree output, and the observations, inputs and actions
where the record has them. Runs that ``crosscheck.json`` marks stable must match to 1e-9. The
others are chaotic (a 1-ulp change in Java's own math moves them), so they must match up to
their first divergence; the terminal summary says how many diverge and where.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from jgea_oracle_data import (
    VARIANTS,
    golden_runs,
    oracle_arenas,
    oracle_trees,
    parsed_trees,
    stable_runs,
)

import oracle_report
from currigen.domains.navigation.sim._jgea import simulate_jgea

TOL = 1e-9
_STATS = ("fitness", "final_d", "mean_d", "dx", "dy")


@dataclass(frozen=True)
class RunMatch:
    """One golden run against the kernel.

    Attributes:
        key: ``tree@arena``.
        stable: the crosscheck's verdict.
        diverges_at: the first recorded step k whose pose, output, observation, inputs or
            action differ by more than TOL; ``STEPS`` if only the statistics differ; None if
            everything matches.
        worst: the largest difference over everything compared.
        exact: everything is bit for bit equal.
    """

    key: str
    stable: bool
    diverges_at: int | None
    worst: float
    exact: bool


def _gap(mine, theirs) -> np.ndarray:
    """Elementwise |mine - theirs|, 0 where both are the same infinity or both NaN."""
    a = np.atleast_1d(np.asarray(mine, dtype=np.float64))
    b = np.atleast_1d(np.asarray(theirs, dtype=np.float64))
    with np.errstate(invalid="ignore"):
        gap = np.abs(a - b)
    gap[(a == b) | (np.isnan(a) & np.isnan(b))] = 0.0
    gap[np.isnan(gap)] = np.inf
    return gap


def _step_gaps(run: dict, poses, outputs, trace) -> dict[int, float]:
    """The largest difference at each recorded step k."""
    gaps: dict[int, float] = {}
    golden = np.array(run["poses"], dtype=np.float64)
    ks = golden[:, 0].astype(int)
    for row, k, y in zip(golden, ks, run["y"], strict=True):
        gaps[int(k)] = max(_gap(poses[k], row[1:]).max(), _gap(outputs[k], y).max())
    for obs in run.get("obs", []):
        k = obs["k"]
        observations, inputs, actions = trace
        gap = max(
            _gap(observations[k], obs["env_obs7"]).max(),
            _gap(inputs[k], obs["inputs21"]).max(),
            _gap(actions[k], obs["action"]).max(),
            _gap(outputs[k], obs["y"]).max(),
        )
        gaps[k] = max(gaps.get(k, 0.0), gap)
    return gaps


def _match(run: dict, stable: bool, stats: dict, poses, outputs, trace) -> RunMatch:
    gaps = _step_gaps(run, poses, outputs, trace)
    stat_gap = max(_gap(stats[name], run[name]).max() for name in _STATS)
    coll_gap = abs(int(stats["n_collision_steps"]) - int(run["n_collision_steps"]))
    late = [k for k in sorted(gaps) if gaps[k] > TOL]
    diverges_at = late[0] if late else None
    if diverges_at is None and (stat_gap > TOL or coll_gap):
        diverges_at = len(poses)
    worst = max(max(gaps.values()), stat_gap, float(coll_gap))
    return RunMatch(f"{run['tree']}@{run['arena']}", stable, diverges_at, worst, worst == 0.0)


@pytest.fixture(scope="module", params=VARIANTS)
def matches(request) -> tuple[str, list[RunMatch]]:
    """Every golden run of one operator variant, compared (54 trees x 16 arenas)."""
    variant = request.param
    trees = parsed_trees()
    tree_ids = [t.id for t in oracle_trees()]
    arenas = oracle_arenas()
    names = list(arenas)
    programs = [trees[t] for t in tree_ids]
    ep = simulate_jgea(programs, [arenas[n] for n in names], operators=variant, record_poses=True)
    with_obs = sorted({r["tree"] for r in golden_runs(variant) if "obs" in r})
    traced = simulate_jgea(
        [trees[t] for t in with_obs],
        [arenas[n] for n in names],
        operators=variant,
        record_observations=True,
    )
    stable = stable_runs(variant)
    out = []
    for run in golden_runs(variant):
        i, j = tree_ids.index(run["tree"]), names.index(run["arena"])
        stats = {name: getattr(ep, name)[i, j] for name in (*_STATS, "n_collision_steps")}
        trace = None
        if run["tree"] in with_obs:
            t = with_obs.index(run["tree"])
            trace = (traced.observations[t, j], traced.inputs[t, j], traced.actions[t, j])
        key = f"{run['tree']}@{run['arena']}"
        out.append(_match(run, stable[key], stats, ep.poses[i, j], ep.outputs[i, j], trace))
    _report(variant, out)
    return variant, out


def _report(variant: str, matches: list[RunMatch]) -> None:
    stable = [m for m in matches if m.stable]
    unstable = [m for m in matches if not m.stable]
    ok = sum(m.diverges_at is None for m in stable)
    diverging = sorted((m for m in unstable if m.diverges_at is not None), key=lambda m: m.key)
    exact = sum(m.exact for m in matches)
    oracle_report.report(
        f"jgea-{variant}-1",
        f"{variant}: stable runs matching to 1e-9: {ok}/{len(stable)}; bit-identical runs: "
        f"{exact}/{len(matches)}; unstable runs diverging: {len(diverging)}/{len(unstable)}",
    )
    if diverging:
        where = ", ".join(f"{m.key} (k={m.diverges_at})" for m in diverging)
        oracle_report.report(f"jgea-{variant}-2", f"{variant}: first divergence: {where}")


def test_the_golden_files_hold_every_tree_in_every_arena(matches):
    variant, runs = matches
    assert len(runs) == len(oracle_trees()) * len(oracle_arenas()) == 864
    assert {m.key for m in runs} == set(stable_runs(variant))


def test_every_stable_run_matches_the_authors_simulator_to_1e_9(matches):
    _, runs = matches
    failed = [
        (m.key, m.diverges_at, m.worst) for m in runs if m.stable and m.diverges_at is not None
    ]
    assert not failed, f"stable runs that differ (key, first step, largest gap): {failed[:10]}"


def test_every_unstable_run_matches_from_its_start_up_to_its_first_divergence(matches):
    _, runs = matches
    # diverges_at is the first recorded step that differs, so every step recorded before it
    # matches by construction; what can fail is the start itself.
    at_start = [m.key for m in runs if not m.stable and m.diverges_at == 0]
    assert not at_start, f"unstable runs that differ from their very first step: {at_start}"
