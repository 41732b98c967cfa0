"""The general Findings (weak drag, strong drag, fit convergence) are computed once per key
and shared by every study: the cache of :func:`arcmax.science.findings.cached_general`."""

from __future__ import annotations

import multiprocessing
import time
from pathlib import Path

import pytest

from arcmax.science import findings


def _fake_build(out: Path, delay: float = 0.0) -> str:
    """A stand-in for build_general: every general file, with content that names the call."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    stamp = f"{time.time_ns()}"
    for name in findings.GENERAL_FILES:
        time.sleep(delay / len(findings.GENERAL_FILES))
        (out / name).write_text(f"{name} {stamp}\n")
    return (out / "general.md").read_text()


def test_two_studies_compute_the_general_findings_once(tmp_path: Path, monkeypatch) -> None:
    """The real computation, counted: the second study copies the first one's files."""
    calls = []
    real = findings.build_general

    def counted(out):
        calls.append(out)
        return real(out)

    monkeypatch.setattr(findings, "build_general", counted)
    cache = tmp_path / "results" / "_shared" / "findings"
    first, reused_first = findings.cached_general(tmp_path / "a" / "findings", cache)
    second, reused_second = findings.cached_general(tmp_path / "b" / "findings", cache)
    assert (reused_first, reused_second) == (False, True)
    assert len(calls) == 1
    assert first == second and "### Weak drag" in first and "### Strong drag" in first
    for name in findings.GENERAL_FILES:
        a = (tmp_path / "a" / "findings" / name).read_bytes()
        assert a == (tmp_path / "b" / "findings" / name).read_bytes(), name
        assert a == (cache / findings.general_key() / name).read_bytes(), name
    # Nothing is left beside the key's folder (no temporary folders).
    assert [p.name for p in cache.iterdir()] == [findings.general_key()]
    # The study's part is written beside the copies, from the shared text.
    md = findings.build_findings(None, tmp_path / "b" / "findings", "b", general=second)
    assert md.count("### Weak drag") == 1 and "no maxima table" in md


def test_the_key_follows_version_and_inputs(monkeypatch) -> None:
    key = findings.general_key()
    assert key.startswith(__import__("arcmax").__version__)
    monkeypatch.setattr(findings, "WEAK_DRAG_P", (*findings.WEAK_DRAG_P, 5.0))
    assert findings.general_key() != key
    monkeypatch.undo()
    import arcmax

    monkeypatch.setattr(arcmax, "__version__", "9.9.9", raising=False)
    assert findings.general_key().startswith("9.9.9-")


def test_an_incomplete_cache_folder_is_computed_again(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(findings, "build_general", _fake_build)
    cache = tmp_path / "cache"
    findings.cached_general(tmp_path / "a", cache)
    (cache / findings.general_key() / "convergence.png").unlink()
    _, reused = findings.cached_general(tmp_path / "b", cache)
    assert not reused
    assert (cache / findings.general_key() / "convergence.png").is_file()
    _, reused = findings.cached_general(tmp_path / "c", cache)
    assert reused


def _worker(out: str, cache: str, queue) -> None:
    import arcmax.science.findings as f

    f.build_general = lambda where: _fake_build(where, delay=0.5)
    text, reused = f.cached_general(out, cache)
    queue.put((text, reused))


@pytest.mark.skipif("fork" not in multiprocessing.get_all_start_methods(), reason="needs fork")
def test_two_studies_at_once_both_get_complete_files(tmp_path: Path) -> None:
    """Both processes find the cache empty and compute; one folder wins, both copy it."""
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    cache = tmp_path / "cache"
    procs = [
        context.Process(target=_worker, args=(str(tmp_path / s), str(cache), queue))
        for s in ("a", "b")
    ]
    for proc in procs:
        proc.start()
    for proc in procs:
        proc.join(30)
        assert proc.exitcode == 0
    results = [queue.get(timeout=5) for _ in procs]
    assert not all(reused for _, reused in results)
    assert results[0][0] == results[1][0]
    assert [p.name for p in cache.iterdir()] == [findings.general_key()]
    kept = cache / findings.general_key()
    for study in ("a", "b"):
        for name in findings.GENERAL_FILES:
            assert (tmp_path / study / name).read_bytes() == (kept / name).read_bytes()


def test_a_second_study_in_the_same_clone_reuses_the_shared_findings(
    small_run: Path, tmp_path: Path
) -> None:
    """The workflow: the small study computed the general findings into results/_shared; a
    second study in the same folder copies them (its findings_general job says so) and its
    run, stale-output cleanup included, leaves the shared folder as it was."""
    import shutil

    from workflow_helpers import make_project, run_snakemake

    project = make_project(tmp_path / "clone")
    shared = small_run / "results" / "_shared"
    assert "computed into" in (small_run / "logs" / "small" / "findings_general.log").read_text()
    shutil.copytree(shared, project / "results" / "_shared")
    (project / "tiny.yaml").write_text(
        "study: tiny\ngrid:\n  model: [vacuum, linear]\n  n: [1.0]\n  v0: [1.0]\n"
    )
    done = run_snakemake(
        project, "results/tiny/findings/findings.md", "--cores", "2", configfile="tiny.yaml"
    )
    assert done.returncode == 0, done.stderr[-3000:]
    log = (project / "logs" / "tiny" / "findings_general.log").read_text()
    assert "reused from results/_shared/findings/" in log
    (key,) = [p.name for p in (project / "results" / "_shared" / "findings").iterdir()]
    assert key == findings.general_key()
    for name in findings.GENERAL_FILES:
        small = (small_run / "results" / "small" / "findings" / name).read_bytes()
        assert (project / "results" / "tiny" / "findings" / name).read_bytes() == small, name
    md = (project / "results" / "tiny" / "findings" / "findings.md").read_text()
    assert md.startswith("## Findings: tiny") and md.count("### Weak drag") == 1
