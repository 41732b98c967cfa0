"""The longest paths a study writes, checked against the file system's limits."""

from __future__ import annotations

from pathlib import Path

from arcmax.models import MODELS
from arcmax.study.errors import ConfigError
from arcmax.study.grid import Study

#: Limits of the file system on a name and on a whole path, bytes (POSIX NAME_MAX and
#: PATH_MAX on Linux), used when :func:`os.pathconf` cannot tell.
_NAME_MAX, _PATH_MAX = 255, 4096


#: A number whose canonical spelling is as long as any can be (18 characters).
_LONGEST_CANONICAL = 1.23456789012e-100


#: Bytes an atomic write adds to a file name for its temporary copy (``arcmax.io``:
#: ``.<name>.<8 random>.tmp``), plus slack.
_TEMP_NAME_EXTRA = 16


def study_paths(study: Study) -> list[str]:
    """The longest paths a study writes, relative to the working directory.

    The study-wide files, every figure, and the sweep, optimum and log files of a point
    whose every path component is as long as any grid point's can be: what
    :func:`check_path_lengths` measures.
    """
    name = study.name
    paths = [
        f"results/{name}.tar.gz",
        f"results/{name}/report.html",
        f"results/{name}/maxima.parquet",
        f"results/{name}/fits/fits.parquet",
        f"logs/{name}/plot_trajectories.log",
        *study.figure_paths(),
    ]
    if study.points:
        # A point at least as long as any, in every path component, without spelling 10^5
        # partitions: the longest model name, and values whose canonical spelling has the
        # most characters any canonical number can have (12 digits, a point, "e-100").
        from dataclasses import replace

        point = replace(
            study.points[0],
            model=max(MODELS, key=len),
            n=_LONGEST_CANONICAL,
            v0=_LONGEST_CANONICAL,
            p=_LONGEST_CANONICAL,
        )
        shard = (point.model, "0000")  # shard files: the model and a four-digit id
        paths += [study.sweep_path(shard), study.work_sweep_path(shard), study.optimum_path(shard)]
        paths.append(f"logs/{name}/sweep_shard/model={point.model}/shard-0000.benchmark.tsv")
    return paths


def check_path_lengths(study: Study, base_dir: str | Path = ".") -> None:
    """Refuse a study whose paths exceed the file system's limits, before any job runs.

    Every name in every path of :func:`study_paths` must leave room for the temporary copy
    of an atomic write (:data:`_TEMP_NAME_EXTRA` bytes) under ``NAME_MAX``; the whole path,
    absolute, under ``PATH_MAX``.

    Raises
    ------
    ConfigError
        Naming the study, the longest offending name and the limit.
    """
    import os

    base = Path(base_dir).resolve()
    try:
        name_max = os.pathconf(base, "PC_NAME_MAX")
        path_max = os.pathconf(base, "PC_PATH_MAX")
    except (OSError, ValueError, AttributeError):  # pragma: no cover - non-POSIX
        name_max, path_max = _NAME_MAX, _PATH_MAX
    limit = name_max - _TEMP_NAME_EXTRA
    for path in study_paths(study):
        for part in path.split("/"):
            size = len(part.encode())
            if size > limit:
                shown = part.replace(study.name, "<study>") if study.name else part
                raise ConfigError(
                    f"study = {study.name!r} ({len(study.name)} characters): the study would "
                    f"write a file or folder {shown!r} of {size} bytes, longer than the {limit}"
                    f" bytes a name may have here ({name_max} less {_TEMP_NAME_EXTRA} for "
                    "temporary copies); use a shorter study name"
                )
        full = len(str(base / path).encode()) + _TEMP_NAME_EXTRA
        if full > path_max:
            raise ConfigError(
                f"study = {study.name!r}: the path {path!r} would be {full} bytes from "
                f"{str(base)!r}, beyond the {path_max} a path may have; use a shorter study "
                "name or a shallower folder"
            )


def interpreter_path_problem(executable: str) -> str | None:
    """Why Snakemake cannot run the workflow's scripts with ``executable``, or None.

    Snakemake runs a ``script:`` job as ``<python> <script>`` through the shell with the
    interpreter's path unquoted (snakemake/snakemake#2645, open for Snakemake 8 and 9), so a
    path with white space in it fails every job with "No such file or directory" (rc 127).
    Checked before any job runs.
    """
    if not any(ch.isspace() for ch in executable):
        return None
    return (
        f"the Python interpreter's path has a space in it ({executable}): Snakemake runs "
        "every script job through that path unquoted (snakemake/snakemake#2645), so each "
        "would fail; move the clone to a path without spaces, or keep its environment "
        "elsewhere: UV_PROJECT_ENVIRONMENT=/path/without/spaces uv run snakemake ..."
    )
