"""What a benchmark record states about how it was made: code, machine, software, load.

Every benchmark (``engine.py``, ``optimum.py``, ``pipeline.py``) calls :func:`provenance` once,
at its start, and stores the result under the record's ``provenance`` key, so that a record
says which commit it measured, on what machine, under which load and by which command.
Standard library only, except the versions of NumPy and Snakemake, read from the installed
packages' metadata (no import).
"""

from __future__ import annotations

import datetime
import os
import platform
import shlex
import subprocess
import sys
from importlib import metadata
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _git(*args: str) -> str | None:
    try:
        done = subprocess.run(
            ["git", "-C", str(REPO), *args], capture_output=True, text=True, check=True
        )
    except (OSError, subprocess.CalledProcessError):
        return None
    return done.stdout.strip()


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _memory_gib() -> float | None:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return round(int(line.split()[1]) / 2**20, 1)
    except (OSError, ValueError, IndexError):
        pass
    return None


def _version(package: str) -> str | None:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None


def provenance(argv: list[str] | None = None) -> dict:
    """The provenance of a benchmark run, taken at its start.

    Parameters
    ----------
    argv : list of str, optional
        The command line; default ``sys.argv``, recorded as ``python <script> <args>``.

    Returns
    -------
    dict
        ``commit`` (full hash of ``HEAD``, or None outside a git checkout), ``dirty`` (True
        when tracked files differ from ``HEAD``, None when unknown), ``date`` (UTC, ISO 8601,
        to the second), ``machine`` (``cpu_model``, ``cores`` as ``os.cpu_count()``,
        ``memory_gib``, ``architecture``, ``os``), ``software`` (Python, NumPy, Snakemake and
        arcmax versions), ``load_average_at_start`` (1, 5 and 15 minutes) and ``command``.
    """
    argv = list(sys.argv if argv is None else argv)
    if argv:
        script = Path(argv[0]).resolve()
        if script.is_relative_to(REPO):
            argv[0] = str(script.relative_to(REPO))
    status = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "commit": _git("rev-parse", "HEAD"),
        "dirty": None if status is None else bool(status),
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "machine": {
            "cpu_model": _cpu_model(),
            "cores": os.cpu_count(),
            "memory_gib": _memory_gib(),
            "architecture": platform.machine(),
            "os": platform.platform(),
        },
        "software": {
            "python": platform.python_version(),
            "numpy": _version("numpy"),
            "snakemake": _version("snakemake"),
            "arcmax": _version("arcmax"),
        },
        "load_average_at_start": [round(x, 2) for x in os.getloadavg()],
        "command": shlex.join(["python", *argv]),
    }


if __name__ == "__main__":
    import json

    print(json.dumps(provenance(), indent=2))
