"""``currigen report``: write the self-contained HTML report of a run or a campaign."""

from __future__ import annotations

import json
from pathlib import Path

import click


@click.command("report")
@click.argument("directory", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option(
    "--no-analysis",
    is_flag=True,
    help="Campaign only: use the existing results, stats/ and figures/ as they are.",
)
@click.option(
    "--runs",
    "with_runs",
    is_flag=True,
    help="Campaign only: also write the report of every complete run (a few seconds each: "
    "it draws the pictures a campaign run skipped); the campaign report links to them.",
)
def report(directory: Path, no_analysis: bool, with_runs: bool) -> None:
    """Write DIRECTORY/report.html for a run or a campaign directory (detected).

    A run report shows the configuration, the whole conversation stage by stage with the
    images that were sent, each case, the metrics and the final policy. A campaign report
    shows the design, the methods, the run status with a link to every run, the figures and
    the statistics (refreshed first). The file is self-contained: images and CSS are inlined,
    no script, no requests.

    Example: currigen report runs/smoke
    """
    from currigen.cli._errors import USAGE, CommandError
    from currigen.report import ReportError, detect_kind, write_report

    try:
        if with_runs:
            if detect_kind(directory) != "campaign":
                raise CommandError(
                    f"--runs applies to a campaign directory, not {directory}", USAGE
                )
            _write_run_reports(directory)
        path = write_report(directory, analyse=not no_analysis)
    except ReportError as error:  # not a run or campaign directory: bad input
        raise CommandError(str(error), USAGE) from None
    click.echo(str(path))


def _write_run_reports(root: Path) -> None:
    """The report of every complete run of the campaign in ``root``, one line each."""
    from currigen.report import write_report

    state_path = root / "campaign_state.json"
    state = json.loads(state_path.read_text(encoding="utf-8")) if state_path.exists() else {}
    done = [r for r in state.get("runs", {}).values() if r.get("status") == "complete"]
    for k, r in enumerate(done, start=1):
        folder = root / str(r["path"])
        try:
            click.echo(f"run {k} of {len(done)}: {write_report(folder)}", err=True)
        except Exception as error:  # one damaged run must not stop the others
            click.echo(f"run {k} of {len(done)}: no report for {folder} ({error})", err=True)
