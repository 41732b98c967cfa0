"""The Findings section of a study's report, generated from its data and the engine.

The section has two parts.

The general results, the same for every study: the weak-drag table, the strong-drag laws
and the convergence of polynomial fits.  :func:`build_general` computes them from the engine
alone into one folder:

- ``weak_drag.csv`` (``p``, ``c1_deg``, ``c2_deg``, ``c2_error_deg``, ``c1_fd_deg``) and
  ``critical_exponents.csv``;
- ``asymptotics.csv``: the strong-drag law per p with fitted constants and uncertainties;
- ``convergence.csv`` (error of a fit's maximum by case, basis and degree) and
  ``degrees_needed.csv``;
- figures ``weak_drag_c1.png``, ``asymptotics.png``, ``convergence.png``;
- ``general.md``: their text.

They depend on nothing but arcmax's code and the inputs named in :func:`general_key` (the
exponents and betas of the tables), so :func:`cached_general` computes them once per key
into a shared cache folder (the workflow's ``results/_shared/findings/<key>/``) and copies
them to each study that asks.  The cache is filled atomically (computed in a temporary
folder, then renamed into place), so two studies that run at once both get complete files,
whichever computes them first.

The study's own results: :func:`build_findings` writes into the study's folder

- ``approx_errors.csv``: ``approx_theta_max`` against the study's own optima, one row per point
  in the formula's range (``model``, ``n``, ``v0``, ``p``, ``beta``, ``theta_max_deg``,
  ``approx_deg``, ``error_deg``);
- ``range.csv`` when the maxima table has ``range_theta_max_deg``;
- ``findings.md`` and ``findings.rst``: the whole section (general text, then the study's;
  Markdown, and reStructuredText for the Snakemake report).

One module per part: :mod:`~arcmax.science.findings_weak`,
:mod:`~arcmax.science.findings_strong`, :mod:`~arcmax.science.findings_convergence` (the
general results), :mod:`~arcmax.science.findings_study` (the study's), and
:mod:`~arcmax.science.findings_format` (tables, figures, reST).  Everything is computed, from
the engine and the study's ``maxima`` table; nothing is typed in.  The tables' columns
(unit, meaning) are described in :data:`arcmax.data.columns.FINDINGS`.  A study without a
(p, beta) map, or without range optima, gets a line saying what cannot be computed and why.
Cost: the general part a few seconds on one core (the engine's optima of the weak- and
strong-drag tables, batched over every exponent, and three figures), once per key; the
study's part well under a second for a small study.
"""

from __future__ import annotations

from pathlib import Path

from arcmax.science.findings_convergence import convergence_section
from arcmax.science.findings_format import markdown_to_rst
from arcmax.science.findings_strong import (
    _BETAS_FAST,
    _BETAS_MID,
    _BETAS_SLOW,
    ASYMPTOTIC_P,
    asymptotics_section,
)
from arcmax.science.findings_study import approx_section, range_section
from arcmax.science.findings_weak import WEAK_DRAG_P, weak_drag_markdown, weak_drag_section


def main(argv: list[str] | None = None) -> int:
    """``python -m arcmax.science.findings --readme``: print the README's weak-drag block."""
    import sys

    if argv is None:
        argv = sys.argv[1:]
    if argv != ["--readme"]:
        print("usage: python -m arcmax.science.findings --readme", file=sys.stderr)
        return 2
    print(weak_drag_markdown())
    return 0


#: The general results' files, as :func:`build_general` writes them; ``general.md`` last.
GENERAL_FILES = (
    "weak_drag.csv",
    "critical_exponents.csv",
    "asymptotics.csv",
    "convergence.csv",
    "degrees_needed.csv",
    "weak_drag_c1.png",
    "asymptotics.png",
    "convergence.png",
    "general.md",
)
#: The study's own files, as :func:`build_findings` writes them.
STUDY_FILES = ("approx_errors.csv", "range.csv", "findings.md", "findings.rst")


def build_general(out_dir: str | Path) -> str:
    """Compute the general results (weak drag, strong drag, fit convergence) into ``out_dir``.

    Writes the files of :data:`GENERAL_FILES` and returns the text of ``general.md``.  They
    depend on arcmax's code and the module's inputs alone (:func:`general_key`), never on a
    study.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from arcmax.io import write_text

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with plt.rc_context({"svg.hashsalt": "arcmax", "font.size": 9}):
        weak, _ = weak_drag_section(out, plt)
        strong = asymptotics_section(out, plt)
        conv = convergence_section(out, plt)
    text = "\n".join([weak, "", strong, "", conv, ""])
    write_text(text, out / "general.md")
    return text


def general_key() -> str:
    """The key of the general results: arcmax's version and a hash of what they depend on.

    The hash covers the source of the ``arcmax`` package (every ``.py`` and ``.json`` file
    under it, so that an edited engine in a development install gets a new key even at the
    same version) and the inputs of the tables: :data:`WEAK_DRAG_P`, :data:`ASYMPTOTIC_P`,
    the strong-drag betas and the convergence cases.  Returns ``"<version>-<12 hex digits>"``,
    a plain folder name.
    """
    import hashlib
    import re

    from arcmax import __version__
    from arcmax.science import convergence as cv

    digest = hashlib.sha256()
    package = Path(__file__).resolve().parents[1]
    for path in sorted(package.rglob("*")):
        if path.suffix in (".py", ".json") and "__pycache__" not in path.parts:
            digest.update(path.relative_to(package).as_posix().encode())
            digest.update(path.read_bytes())
    inputs = (
        WEAK_DRAG_P,
        ASYMPTOTIC_P,
        _BETAS_FAST.tolist(),
        _BETAS_MID.tolist(),
        _BETAS_SLOW.tolist(),
        repr(cv.DEFAULT_CASES),
        cv.PAPER_GRID_RAD.tolist(),
    )
    digest.update(repr(inputs).encode())
    version = re.sub(r"[^A-Za-z0-9._-]", "_", __version__)
    return f"{version}-{digest.hexdigest()[:12]}"


#: The file that marks a complete cache folder: written last, before the folder is renamed.
_CACHE_MANIFEST = "manifest.json"


def cached_general(out_dir: str | Path, cache_root: str | Path) -> tuple[str, bool]:
    """The general results in ``out_dir``, computed once per :func:`general_key`.

    Parameters
    ----------
    out_dir : path
        Folder to receive the files of :data:`GENERAL_FILES` (a study's ``findings/``).
    cache_root : path
        Folder of the cache; the results of a key live in ``cache_root/<key>/``.

    Returns
    -------
    text : str
        The text of ``general.md``.
    reused : bool
        True if the key's folder was complete and only copied; False if this call computed
        it.

    Notes
    -----
    A complete cache folder holds every file of :data:`GENERAL_FILES` and ``manifest.json``
    (key, version, file sizes).  A missing or incomplete one is computed in a temporary
    folder beside it and renamed into place in one step; when another process has put a
    complete folder there first, its files are used and the temporary one is removed.  The
    copies are byte for byte the cached files.
    """
    import json
    import os
    import shutil
    import tempfile

    from arcmax import __version__
    from arcmax.io import atomic_output, current_umask

    key = general_key()
    root = Path(cache_root)
    final = root / key
    reused = _complete(final)
    if not reused:
        root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{key}.", dir=root))
        try:
            build_general(tmp)
            manifest = {
                "key": key,
                "arcmax_version": __version__,
                "files": {name: (tmp / name).stat().st_size for name in GENERAL_FILES},
            }
            (tmp / _CACHE_MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n")
            os.chmod(tmp, 0o777 & ~current_umask())  # mkdtemp makes it private
            if final.exists() and not _complete(final):  # a broken folder: set it aside
                shutil.rmtree(final, ignore_errors=True)
            try:
                os.rename(tmp, final)
            except OSError:  # another process was first: its folder is complete, keep it
                if not _complete(final):
                    raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name in GENERAL_FILES:
        with atomic_output(out / name) as part:
            shutil.copyfile(final / name, part)
    return (final / "general.md").read_text(encoding="utf-8"), reused


def _complete(folder: Path) -> bool:
    """Whether ``folder`` is a complete cache folder: its manifest and every file, of the
    sizes the manifest records."""
    import json

    try:
        files = json.loads((folder / _CACHE_MANIFEST).read_text())["files"]
        return set(files) == set(GENERAL_FILES) and all(
            (folder / name).stat().st_size == size for name, size in files.items()
        )
    except (OSError, ValueError, KeyError, TypeError):
        return False


def build_findings(
    maxima, out_dir: str | Path, study: str = "", general: str | None = None
) -> str:
    """Write the Findings section and the study's tables into ``out_dir``; return the text.

    Parameters
    ----------
    maxima : pandas.DataFrame or None
        The study's maxima table (``model``, ``p``, ``beta``, ``theta_max_deg``, optionally
        ``range_theta_max_deg``); None if it has none.
    out_dir : path
        Folder for ``findings.md``, ``findings.rst`` and the study's CSV tables.
    study : str
        The study's name, for the heading.
    general : str, optional
        The text of the general results (``general.md``), already in ``out_dir`` with their
        tables and figures (:func:`cached_general`); computed there by :func:`build_general`
        when not given.
    """
    from arcmax.io import write_text

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if general is None:
        general = build_general(out)
    parts = [
        f"## Findings{': ' + study if study else ''}",
        "",
        "Generated from this study's maxima and the engine "
        "(`arcmax.science.findings`); every number below is computed, none typed in. The "
        "first three parts (weak drag, strong drag, fit convergence) do not depend on the "
        "study: they are computed once per arcmax version and shared by every study.",
        "",
        general,
        range_section(out, maxima),
        "",
        approx_section(out, maxima),
        "",
    ]
    md = "\n".join(parts)
    write_text(md, out / "findings.md")
    write_text(markdown_to_rst(md), out / "findings.rst")
    return md


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
