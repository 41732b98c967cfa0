"""Running the Snakemake workflow from tests: a copy of the project in a temporary folder.

Each run uses a fresh copy of the workflow files (``Snakefile``, ``workflow/``, ``config/``,
``uv.lock``) and the test configs, so nothing under the repository's own ``results/`` is
touched, and runs in parallel folders never share a lock.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CONFIGS = Path(__file__).resolve().parent / "configs"
#: Files and folders of the repository a workflow run needs (and its archive holds, so that
#: the archived study can be run again: the package's source, its project file and lock).
PROJECT_FILES = (
    "Snakefile",
    "workflow",
    "config",
    "profiles",
    "uv.lock",
    "pyproject.toml",
    "README.md",
    "src",
)


def run_fresh_python(code: str) -> str:
    """Run ``code`` in a fresh interpreter (this one's executable); return its standard output.

    Fails the test, with the interpreter's standard error, when it exits non-zero.
    """
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def make_project(where: Path) -> Path:
    """Copy the workflow files and the test configs into ``where`` and return it."""
    where.mkdir(parents=True, exist_ok=True)
    for name in PROJECT_FILES:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, where / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, where / name)
    shutil.copytree(CONFIGS, where / "tests" / "configs")
    return where


def snakemake_command(*args: str, configfile: str | None = None) -> list[str]:
    """The command line of a Snakemake run with this interpreter."""
    cmd = [sys.executable, "-m", "snakemake", *args]
    if configfile:
        cmd += ["--configfile", configfile]
    return cmd


def run_snakemake(
    project: Path, *args: str, configfile: str | None = None, timeout: float = 300
) -> subprocess.CompletedProcess[str]:
    """Run Snakemake in ``project`` and return the finished process (never raises on status)."""
    return subprocess.run(
        snakemake_command(*args, configfile=configfile),
        cwd=project,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=_env(),
    )


def start_snakemake(project: Path, *args: str, configfile: str | None = None) -> subprocess.Popen:
    """Start Snakemake in ``project`` in its own process group; output goes to files."""
    out = open(project / "snakemake.out", "w")
    return subprocess.Popen(
        snakemake_command(*args, configfile=configfile),
        cwd=project,
        stdout=out,
        stderr=subprocess.STDOUT,
        text=True,
        env=_env(),
        start_new_session=True,
    )


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env.pop("SNAKEMAKE_PROFILE", None)
    return env


def wait_for(predicate, timeout: float = 120, interval: float = 0.05) -> bool:
    """Poll ``predicate`` until it is true or ``timeout`` seconds pass."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(interval)
    return False


def tree_digest(root: Path, skip: tuple[str, ...] = ()) -> dict[str, str]:
    """SHA-256 of every file under ``root`` by relative path (names in ``skip`` left out)."""
    out = {}
    for path in sorted(root.rglob("*")):
        if path.is_file() and not any(part in skip for part in path.relative_to(root).parts):
            out[path.relative_to(root).as_posix()] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def tree_state(root: Path) -> dict[str, tuple[int, int]]:
    """(size, mtime_ns) of every file and folder under ``root``: to see that nothing changed."""
    if not root.exists():
        return {}
    return {
        p.relative_to(root).as_posix(): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in sorted(root.rglob("*"))
    }


def job_counts(output: str) -> dict[str, int]:
    """The "Job stats" table of a Snakemake (dry) run: rule -> number of jobs."""
    counts: dict[str, int] = {}
    if "Job stats:" not in output:
        return counts
    table = output.split("Job stats:", 1)[1]
    for line in table.splitlines()[3:]:
        match = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if not match:
            break
        if match.group(1) != "total":
            counts[match.group(1)] = int(match.group(2))
    return counts


def assert_same_results(project: Path, reference: Path, study: str) -> None:
    """``results/`` of two runs of a study hold the same bytes: every file, and every member
    of the archive but its crate (which records where the run ran: a SLURM run's executor and
    job ids) and ``manifest.json`` (which holds the crate's checksum); no temporary file."""
    import tarfile

    def members(root: Path) -> dict[str, bytes]:
        with tarfile.open(root / "results" / f"{study}.tar.gz", "r:gz") as tar:
            return {m.name: tar.extractfile(m).read() for m in tar if m.isfile()}

    archive = f"{study}.tar.gz"
    got, want = (tree_digest(p / "results", skip=(archive,)) for p in (project, reference))
    assert len(want) > 10 and got == want
    skip = {f"{study}/ro-crate-metadata.json", f"{study}/manifest.json"}
    have, expected = members(project), members(reference)
    assert set(have) == set(expected) and skip <= set(expected)
    assert {n: d for n, d in have.items() if n not in skip} == {
        n: d for n, d in expected.items() if n not in skip
    }
    hidden = list((project / "results").rglob(".*"))
    assert hidden == [], hidden


def local_rules() -> set[str]:
    """The rules the workflow declares local (``localrules`` or ``localrule: True``): on a
    cluster they run beside Snakemake, never as cluster jobs (a dry run with ``--cores`` does
    not mark them)."""
    names: set[str] = set()
    for path in sorted((REPO / "workflow" / "rules").glob("*.smk")):
        text = path.read_text()
        for block in re.findall(r"^localrules:\n((?:[ \t]+\w+,?\n)+)", text, re.M):
            names |= {name.strip(" \t,") for name in block.splitlines() if name.strip()}
        # and the rules that say so themselves (``localrule: True``)
        for name, body in re.findall(r"^rule (\w+):\n((?:[ \t]+.*\n|\n)+)", text, re.M):
            if re.search(r"^[ \t]+localrule: True$", body, re.M):
                names.add(name)
    return names
