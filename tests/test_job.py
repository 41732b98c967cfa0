"""The start of every pipeline job (arcmax.job): log, thread budget, SIGTERM."""

import os
import platform
import signal
import subprocess
import sys
import textwrap

import pytest


def run(code: str, tmp_path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_start_job_logs_and_limits_threads_before_numpy(tmp_path):
    done = run(
        """
        import os, sys, types
        from arcmax.job import THREAD_VARIABLES, start_job
        start_job(types.SimpleNamespace(log=["job.log"], threads=3))
        print("to the log")
        import numpy
        sys.__stdout__.write(",".join(os.environ[name] for name in THREAD_VARIABLES))
        """,
        tmp_path,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout == ",".join(["3"] * 5)
    assert (tmp_path / "job.log").read_text() == "to the log\n"


def test_limit_threads_refuses_after_numpy(tmp_path):
    done = run(
        """
        import numpy
        from arcmax.job import limit_threads
        limit_threads(1)
        """,
        tmp_path,
    )
    assert done.returncode != 0
    assert "must run before numpy is imported" in done.stderr


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")
def test_sigterm_unwinds_finally_blocks(tmp_path):
    done = run(
        f"""
        import os, types
        from arcmax.job import start_job
        start_job(types.SimpleNamespace(log=["job.log"], threads=1))
        try:
            os.kill(os.getpid(), {int(signal.SIGTERM)})
        finally:
            open("cleaned", "w").close()
        """,
        tmp_path,
    )
    assert done.returncode == 128 + signal.SIGTERM
    assert (tmp_path / "cleaned").exists()


@pytest.mark.skipif(
    not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc",
    reason="glibc's mallopt",
)
def test_keep_freed_memory_cuts_a_shards_page_faults(tmp_path):
    """A shard's numerics, after keep_freed_memory, reuse freed memory: under 0.8 of the page
    faults of the same 402-point shard with malloc's defaults (measured: 0.69)."""
    code = """
        import resource, sys
        from arcmax.job import keep_freed_memory
        if sys.argv[1] == "tuned":
            assert keep_freed_memory()
        from arcmax.data.compute import compute_shard
        from arcmax.study import angle_grid_deg, make_point
        points = [make_point("power", n, 1.0, p) for n in (0.01, 0.3, 10.0) for p in (0.5, 3.0)]
        angles = angle_grid_deg(0.5, 90.0, 0.5)
        compute_shard("power", "0000", points[:1], 1.0, angles)  # imports, first allocations
        before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        compute_shard("power", "0000", points * 67, 1.0, angles)
        print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
        """
    faults = {}
    for mode in ("default", "tuned"):
        done = subprocess.run(
            [sys.executable, "-c", textwrap.dedent(code), mode],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0, done.stderr
        faults[mode] = int(done.stdout)
    assert faults["tuned"] < 0.8 * faults["default"], faults
