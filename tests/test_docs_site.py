"""The documentation site, built with the documented command and opened in a real browser.

The site is ``docs/_build/html`` from ``uv run --group docs sphinx-build -W -n -b html docs
docs/_build/html``.  It is built here when missing or older than any of its sources (the
pages, the code whose tables and docstrings it prints, the benchmark records); ``.ci/run``
builds it just before the tests, so there it is reused.  Uses Debian's chromium through
Playwright, as ``tests/test_report.py`` does: skipped when chromium is absent outside CI,
a failure under ``ARCMAX_REQUIRE_BROWSER=1``.  With ``ARCMAX_DOCS_SCREENSHOTS=<folder>`` each
opened page is also saved there as a PNG.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
SITE = DOCS / "_build" / "html"
SOURCES = (
    DOCS,
    ROOT / "src" / "arcmax",
    ROOT / "benchmarks",
    ROOT / "workflow" / "schemas",
    ROOT / "CHANGELOG.md",
)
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
#: The pages opened in the browser: the start page, the API, the config reference, an example.
PAGES = (
    "index.html",
    "reference/api.html",
    "reference/config.html",
    "auto_examples/plot_2_baseball.html",
)
HREF = re.compile(r"""<a\s[^>]*?href="([^"]*)\"""")
SRC = re.compile(r"""<img\s[^>]*?src="([^"]*)\"""")
ID = re.compile(r"""\bid="([^"]*)\"""")


def _newest_source() -> float:
    newest = 0.0
    for source in SOURCES:
        files = [source] if source.is_file() else source.rglob("*")
        for path in files:
            skip = {"_build", "auto_examples", "__pycache__"}
            if skip.intersection(path.parts) or not path.is_file():
                continue
            newest = max(newest, path.stat().st_mtime)
    return newest


@pytest.fixture(scope="module")
def site() -> Path:
    # Sphinx rewrites its environment at every build, and only the pages that changed.
    stamp = SITE / ".doctrees" / "environment.pickle"
    if stamp.exists() and stamp.stat().st_mtime >= _newest_source():
        return SITE
    pytest.importorskip("sphinx", reason="the docs group: uv run --group docs pytest")
    command = [sys.executable, "-m", "sphinx", "-W", "-n", "-b", "html", "docs", str(SITE)]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, (done.stdout + done.stderr)[-4000:]
    return SITE


def _internal_targets(page: Path, html: str) -> list[tuple[Path, str]]:
    """The files (and fragments) that a page's internal links and images point at."""
    targets = []
    for url in [*HREF.findall(html), *SRC.findall(html)]:
        parts = urlsplit(url)
        if parts.scheme or parts.netloc or url.startswith("mailto:"):
            continue  # external: the build has no network, so these are not checked
        path = page if not parts.path else (page.parent / unquote(parts.path)).resolve()
        if path.is_dir():
            path = path / "index.html"
        targets.append((path, unquote(parts.fragment)))
    return targets


def test_every_internal_link_and_image_resolves(site: Path) -> None:
    pages = sorted(site.rglob("*.html"))
    assert len(pages) > 20, pages
    ids: dict[Path, set[str]] = {}
    broken = []
    for page in pages:
        for target, fragment in _internal_targets(page, page.read_text(errors="replace")):
            if not target.exists():
                broken.append(f"{page.relative_to(site)} -> {target}")
                continue
            if fragment and target.suffix == ".html":
                if target not in ids:
                    ids[target] = set(ID.findall(target.read_text(errors="replace")))
                if fragment not in ids[target]:
                    broken.append(f"{page.relative_to(site)} -> {target.name}#{fragment}")
    assert not broken, "\n".join(broken[:30])


def test_reference_pages_list_every_key_column_and_figure(site: Path) -> None:
    sys.path.insert(0, str(DOCS / "_ext"))
    from arcmax_reference import config_keys

    from arcmax.data.columns import COLUMNS
    from arcmax.figures import FIGURES

    schema = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
    config = (site / "reference" / "config.html").read_text()
    keys = [key for key, _ in config_keys(schema)]
    assert {"study", "grid.n", "grid.beta.scale", "angles.step", "plots.featured.v0"} <= set(keys)
    missing = [key for key in keys if f"<h2>{key}<a" not in config]
    assert not missing, missing

    columns = (site / "reference" / "columns.html").read_text()
    missing = [name for name in COLUMNS if f'<span class="pre">{name}</span>' not in columns]
    assert not missing, missing

    figures = (site / "reference" / "figures.html").read_text()
    for fig in FIGURES:
        assert f'src="../_images/{fig.key}.png"' in figures, fig.key

    api = (site / "reference" / "api.html").read_text()
    for name in ("sweep", "optimum", "optima", "approx_theta_max"):
        assert f'id="arcmax.{name}"' in api, name


def _browser_or_skip():
    if not Path(CHROMIUM).exists():
        if os.environ.get("ARCMAX_REQUIRE_BROWSER") or os.environ.get("CI"):
            pytest.fail(f"chromium is missing ({CHROMIUM}); .ci/run installs it with apt-get")
        pytest.skip("chromium is not installed (apt-get install chromium)")
    return pytest.importorskip("playwright.sync_api")


def test_pages_in_a_browser(site: Path) -> None:
    api = _browser_or_skip()
    shots = os.environ.get("ARCMAX_DOCS_SCREENSHOTS")
    with api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            messages: list[tuple[str, str]] = []
            requests: list[str] = []
            page.on("console", lambda m: messages.append((m.type, m.text)))
            page.on("pageerror", lambda e: messages.append(("pageerror", str(e))))
            page.on("request", lambda r: requests.append(r.url))
            for name in PAGES:
                messages.clear()
                page.goto((site / name).as_uri())
                page.wait_for_load_state("load")
                assert "System Message" not in page.inner_text("body"), name

                # Every image decodes.
                images = page.evaluate(
                    "[...document.images].map(i => [i.currentSrc, i.complete, i.naturalWidth])"
                )
                bad = [src for src, complete, width in images if not complete or width == 0]
                assert not bad, (name, bad)

                # Every internal link of the page leads to a page that exists.
                links = page.evaluate("[...document.links].map(a => a.href)")
                for link in links:
                    parts = urlsplit(link)
                    if parts.scheme == "file":
                        assert Path(unquote(parts.path)).exists(), (name, link)

                errors = [m for m in messages if m[0] in ("error", "pageerror")]
                assert not errors, (name, errors)
                if shots:
                    Path(shots).mkdir(parents=True, exist_ok=True)
                    stem = name.replace("/", "_").removesuffix(".html")
                    page.screenshot(path=str(Path(shots) / f"docs_{stem}.png"), full_page=False)
            # Nothing is fetched from the network: the site works offline.
            remote = [url for url in requests if urlsplit(url).scheme in ("http", "https")]
            assert not remote, remote
        finally:
            browser.close()
