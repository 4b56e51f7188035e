"""The reports render in headless Chromium: images decode, tables show, no console errors.

The report itself runs no script. The test appends a tiny probe script to a copy of it, which
writes what the browser sees (decoded images, tables) into the DOM, read back with --dump-dom.
CI must install Chromium (``apt-get install -y chromium``); without it the test is skipped
locally and fails under ``CI=true``.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from report_helpers import make_campaign_dir, make_run

from currigen.report import write_report

pytestmark = pytest.mark.timeout(180)

_PROBE = """<script>
window.addEventListener("load", () => {
  const imgs = Array.from(document.images);
  const ok = imgs.filter(i => i.complete && i.naturalWidth > 0).length;
  const p = document.createElement("pre");
  p.id = "probe";
  p.textContent = `PROBE images=${imgs.length} decoded=${ok} tables=${
    document.querySelectorAll("table").length} width=${document.body.scrollWidth}`;
  document.body.appendChild(p);
});
</script>"""


def _chromium() -> str:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        if os.environ.get("CI") == "true":
            pytest.fail("chromium is not installed; .ci/run must `apt-get install -y chromium`")
        pytest.skip("chromium is not installed (apt-get install -y chromium); required in CI")
    return path


def _run_chromium(
    browser: str, page: Path, profile: Path, *extra: str
) -> subprocess.CompletedProcess:
    args = [
        browser,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--disable-dev-shm-usage",
        f"--user-data-dir={profile}",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=5000",
        *extra,
        page.as_uri(),
    ]
    return subprocess.run(args, capture_output=True, text=True, timeout=120, check=False)


def _check(browser: str, report: Path, tmp_path: Path) -> None:
    probe = tmp_path / f"probe_{report.parent.name}.html"
    probe.write_text(report.read_text(encoding="utf-8").replace("</body>", _PROBE + "</body>"))
    done = _run_chromium(browser, probe, tmp_path / "profile", "--dump-dom")
    match = re.search(r"PROBE images=(\d+) decoded=(\d+) tables=(\d+) width=(\d+)", done.stdout)
    assert match, f"probe not found; chromium said:\n{done.stderr[-2000:]}"
    images, decoded, tables, width = map(int, match.groups())
    assert images > 0 and decoded == images, f"{images - decoded} image(s) failed to decode"
    assert tables > 0
    console = [ln for ln in done.stderr.splitlines() if "CONSOLE" in ln or "Uncaught" in ln]
    assert not console, "\n".join(console)
    assert "Failed to load resource" not in done.stderr
    shot = tmp_path / f"{report.parent.name}.png"
    _run_chromium(
        browser,
        report,
        tmp_path / "profile2",
        f"--screenshot={shot}",
        "--window-size=1200,1600",
        "--hide-scrollbars",
    )
    assert shot.exists() and shot.stat().st_size > 10_000
    keep = os.environ.get("CURRIGEN_KEEP_SCREENSHOTS")
    if keep:  # for a human look: CURRIGEN_KEEP_SCREENSHOTS=/tmp pytest ...
        shutil.copy(shot, Path(keep) / shot.name)


def test_run_report_renders_with_every_image_decoded(tmp_path):
    browser = _chromium()
    report = write_report(make_run(tmp_path / "run"))
    _check(browser, report, tmp_path)


def test_campaign_report_renders_with_every_image_decoded(tmp_path):
    browser = _chromium()
    report = write_report(make_campaign_dir(tmp_path / "campaign"))
    _check(browser, report, tmp_path)
