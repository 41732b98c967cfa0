"""arcmax.data.stale: what the stale-output cleanup lists and deletes.

The cleanup rule runs beside other jobs, and Snakemake reads the workflow again in the
process that runs it, so the cleanup must never take another job's file being written
(``atomic_output``'s ``.<name>.<random>.tmp``) for a stale output, nor remove a folder that
a job has just made to write into.
"""

from __future__ import annotations

from pathlib import Path

from arcmax.data.stale import remove_stale_outputs, stale_outputs
from arcmax.io import atomic_output, is_partial


def _touch(path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"x")
    return path.as_posix()


def test_a_file_being_written_is_never_stale(tmp_path: Path) -> None:
    root = tmp_path / "results" / "s"
    keep = {_touch(root / "figures" / "fig8.png")}
    stray = _touch(root / "figures" / "extra.png")
    with atomic_output(root / "figures" / "fig12.pdf") as tmp:
        tmp.write_bytes(b"%PDF")
        assert is_partial(tmp)
        assert stale_outputs(root, keep) == [stray]
        assert remove_stale_outputs(root, keep) == [stray]
        assert tmp.exists()
    assert (root / "figures" / "fig12.pdf").read_bytes() == b"%PDF"


def test_only_the_folders_emptied_by_the_cleanup_go(tmp_path: Path) -> None:
    root = tmp_path / "results" / "s"
    old = _touch(root / "sweeps" / "model=power" / "shard-0003.parquet")
    made = root / "sweeps" / "model=linear"  # made by a job about to write into it
    made.mkdir(parents=True)
    assert remove_stale_outputs(root, set()) == [old]
    assert not (root / "sweeps" / "model=power").exists()
    assert made.is_dir() and (root / "sweeps").is_dir()


def test_only_listed_files_go_when_a_list_is_given(tmp_path: Path) -> None:
    root = tmp_path / "results" / "s"
    first = _touch(root / "optima" / "a.parquet")
    later = _touch(root / "optima" / "b.parquet")
    assert remove_stale_outputs(root, set(), listed=[first]) == [first]
    assert Path(later).exists()
