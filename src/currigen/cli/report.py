"""``currigen report``: write the self-contained HTML report of a run or a campaign."""

from __future__ import annotations

from pathlib import Path

import click


@click.command("report")
@click.argument("directory", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option(
    "--no-analysis",
    is_flag=True,
    help="Campaign only: use the existing results, stats/ and figures/ as they are.",
)
def report(directory: Path, no_analysis: bool) -> None:
    """Write DIRECTORY/report.html for a run or a campaign directory (detected).

    A run report shows the configuration, the whole conversation stage by stage with the
    images that were sent, each case, the metrics and the final policy. A campaign report
    shows the design, the methods, the run status, the figures and the statistics (refreshed
    first). The file is self-contained: images and CSS are inlined, no script, no requests.

    Example: currigen report runs/smoke
    """
    from currigen.cli._errors import USAGE, CommandError
    from currigen.report import ReportError, write_report

    try:
        path = write_report(directory, analyse=not no_analysis)
    except ReportError as error:  # not a run or campaign directory: bad input
        raise CommandError(str(error), USAGE) from None
    click.echo(str(path))
