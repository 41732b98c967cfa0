"""The Snakemake report of a small study, opened in a real (headless) browser.

Uses Debian's chromium (``apt-get install chromium``) through Playwright, never Playwright's
own browser download.  Skipped only when chromium is absent outside CI; ``.ci/run`` installs
it and sets ``ARCMAX_REQUIRE_BROWSER=1``, which turns a missing browser into a failure.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest
from workflow_fixtures import SMALL_CONFIG
from workflow_helpers import run_snakemake

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
#: Snakemake's report loads Tailwind from its CDN and the browser warns about it: allowed.
ALLOWED_CONSOLE = re.compile(r"cdn\.tailwindcss\.com should not be used in production")
#: A readable label: "Figure 5: arc length ..." or a capitalised phrase; never a path.
LABEL = re.compile(r"^(Figure \d+: [a-z].+|[A-Z][a-z].+)$")


def _browser_or_skip():
    if not Path(CHROMIUM).exists():
        if os.environ.get("ARCMAX_REQUIRE_BROWSER") or os.environ.get("CI"):
            pytest.fail(f"chromium is missing ({CHROMIUM}); .ci/run installs it with apt-get")
        pytest.skip("chromium is not installed (apt-get install chromium)")
    return pytest.importorskip("playwright.sync_api")


@pytest.fixture(scope="module")
def report_html(small_run: Path) -> Path:
    target = small_run / "report.html"
    done = run_snakemake(small_run, "--report", str(target), configfile=SMALL_CONFIG)
    assert done.returncode == 0, done.stderr[-3000:]
    return target


def test_report_in_a_browser(report_html: Path) -> None:
    api = _browser_or_skip()
    messages: list[tuple[str, str]] = []
    with api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        try:
            page = browser.new_page()
            page.on("console", lambda m: messages.append((m.type, m.text)))
            page.on("pageerror", lambda e: messages.append(("pageerror", str(e))))
            page.goto(report_html.as_uri())
            page.wait_for_selector("h1.title", timeout=20_000)

            # A real page title, set from the description's heading.
            page.wait_for_function("document.title !== 'Snakemake Report'", timeout=5_000)
            assert page.title().startswith("arcmax study report")
            assert "System Message" not in page.inner_text("body")  # no docutils warnings

            # Every result entry: a readable label, no raw paths.
            entries = page.evaluate(
                "Object.values(results).map(r => ({labels: r.labels, mime: r.mime_type,"
                " uri: r.data_uri, name: r.name}))"
            )
            figures = [e for e in entries if e["mime"] == "image/png"]
            assert len(figures) >= 10, [e["name"] for e in entries]
            for entry in entries:
                labels = list((entry["labels"] or {}).values())
                assert labels, f"{entry['name']} has no label"
                for label in labels:
                    assert LABEL.match(label), label
                    assert "results/" not in label and ".png" not in label, label
            numbered = {
                int(e["labels"]["figure"].split(":")[0].split()[1])
                for e in figures
                if e["labels"]["figure"].startswith("Figure ")
            }
            assert set(range(2, 11)) <= numbered, sorted(numbered)

            # The landing page starts at the top of the window, at both widths (the
            # template centred it vertically: a blank band above the heading).
            for width in (1400, 1000):
                page.set_viewport_size({"width": width, "height": 1100})
                page.wait_for_timeout(200)
                top = page.evaluate(
                    "document.querySelector('h1.title').getBoundingClientRect().top"
                )
                assert top < 40, (width, top)
            page.set_viewport_size({"width": 1400, "height": 900})

            # Every image decodes in the browser.
            widths = page.evaluate(
                """async (uris) => Promise.all(uris.map(uri => new Promise(done => {
                    const img = new Image();
                    img.onload = () => done(img.naturalWidth);
                    img.onerror = () => done(0);
                    img.src = uri;
                })))""",
                [e["uri"] for e in figures],
            )
            names = [e["name"] for e in figures]
            assert all(w > 0 for w in widths), dict(zip(names, widths, strict=True))

            # The figures as a user opens them: category, entry, view button, image.
            # Subcategories and entries in figure order (sorted as text by the report).
            page.get_by_text("Figures", exact=True).first.click()
            menu = page.get_by_text(re.compile(r"^Figures \d")).all_inner_texts()
            assert menu == [
                "Figures 2-4: trajectories",
                "Figures 5-7, 9: arc length",
                "Figures 8, 10-12: summaries",
            ], menu
            page.get_by_text("Figures 8, 10-12: summaries", exact=True).first.click()
            page.get_by_text("Figure 08:").first.wait_for()
            shown_numbers = [
                int(m.group(1))
                for text in page.locator("tr td:first-child").all_inner_texts()
                if (m := re.match(r"Figure (\d+):", text))
            ]
            assert shown_numbers == sorted(shown_numbers) and shown_numbers[:2] == [8, 10]
            page.get_by_text("Figures", exact=True).first.click()
            page.get_by_text("Figures 5-7, 9: arc length", exact=True).first.click()
            page.get_by_text("Figure 05: arc length against launch angle, linear drag").wait_for()
            row = page.locator("tr", has_text="Figure 05: arc length against launch angle")
            row.locator("a").first.click()
            shown = page.locator("img").filter(has_not=page.locator("[width='1']"))
            page.wait_for_function(
                "[...document.images].some(i => i.naturalWidth > 100)", timeout=10_000
            )
            assert shown.count() >= 1

            # The maxima table is shown as a table, with units, not downloaded.
            page.get_by_text("Results", exact=True).first.click()
            page.get_by_text("Tables", exact=True).first.click()
            row = page.locator("tr", has_text="Maxima")
            row.locator("a").first.click()
            frame_el = page.wait_for_selector("iframe", timeout=10_000)
            frame = frame_el.content_frame()
            frame.wait_for_selector("table#maxima")
            header = frame.locator("table#maxima thead tr").nth(0).inner_text()
            units = frame.locator("table#maxima thead tr").nth(1).inner_text()
            assert "theta_max_deg" in header and "arc_length_max" in header
            assert "degrees" in units and "m/s" in units
            import pandas as pd

            maxima = pd.read_parquet(report_html.parent / "results" / "small" / "maxima.parquet")
            assert frame.locator("table#maxima tbody tr").count() == len(maxima)
            # n in each row's unit; the page no wider than its frame at either width (a
            # table wider than the frame scrolls inside its own box).
            assert "per row" in units
            quadratic = frame.locator("table#maxima tbody tr", has_text="quadratic").first
            assert "1/m" in quadratic.inner_text()
            for width in (1400, 1000):
                page.set_viewport_size({"width": width, "height": 900})
                page.wait_for_timeout(200)
                wide, window = frame.evaluate(
                    "[document.documentElement.scrollWidth, window.innerWidth]"
                )
                assert wide <= window, (width, wide, window)
        finally:
            browser.close()
    errors = [
        (kind, text)
        for kind, text in messages
        if kind in ("error", "pageerror", "warning") and not ALLOWED_CONSOLE.search(text)
    ]
    assert not errors, errors
