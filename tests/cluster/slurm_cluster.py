"""A real single-node SLURM cluster for the tests: brought up by ``slurm_up.sh``, taken down by
``slurm_down.sh`` (both beside this file), and the queries the tests make of it.

Where the cluster cannot run (not root, no apt-get, a package that will not install), the
tests that need it skip with the reason, unless ``ARCMAX_REQUIRE_SLURM`` or ``CI`` is set
(``.ci/run`` sets the first): then they fail, so that CI never passes without them.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
UP = HERE / "slurm_up.sh"
DOWN = HERE / "slurm_down.sh"
#: slurm_up.sh's exit status where the cluster cannot run on this machine.
CANNOT_RUN = 2
#: The variables that make the real-cluster tests required, in order.
REQUIRE = ("ARCMAX_REQUIRE_SLURM", "CI")


def required_by() -> str | None:
    """The variable that makes the real-cluster tests required, or None."""
    for name in REQUIRE:
        if os.environ.get(name, "").strip().lower() not in ("", "0", "false", "no"):
            return name
    return None


@dataclass
class Cluster:
    """A running test cluster: its state folder, node and the environment to talk to it."""

    state: Path
    accounting: bool
    node: str = ""
    env: dict[str, str] = field(default_factory=dict)
    up_seconds: float = 0.0

    def run(self, *argv: str, check: bool = True) -> str:
        """Run a SLURM client command against this cluster; return its standard output."""
        done = subprocess.run(argv, capture_output=True, text=True, env=self.env, timeout=60)
        if check and done.returncode != 0:
            raise AssertionError(f"{' '.join(argv)}: exit {done.returncode}: {done.stderr}")
        return done.stdout

    def jobs(self, name: str | None = None) -> list[dict[str, str]]:
        """The jobs slurmctld still knows (``scontrol show job``), of the given name if one
        is given: every field of each."""
        out = []
        for block in self.run("scontrol", "show", "job", "--oneliner").splitlines():
            fields = dict(re.findall(r"(\w[\w:/]*)=(\S*)", block))
            if fields and (name is None or fields.get("JobName") == name):
                out.append(fields)
        return out

    def states(self, name: str) -> dict[str, str]:
        """Job id -> state of the jobs of the given name, from squeue (all states)."""
        text = self.run("squeue", "-h", "-t", "all", "--name", name, "-o", "%i|%T")
        return dict(line.split("|", 1) for line in text.split())

    def node_state(self) -> str:
        return self.run("sinfo", "-h", "-n", self.node, "-o", "%T").strip()


def _env(state: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "SNAKEMAKE_"))}
    env["SLURM_CONF"] = str(state / "slurm.conf")
    return env


def state_folder() -> Path:
    """A new state folder under the system's temporary folder that munged and mariadbd, which
    run as their own users, can reach (pytest's temporary folders are private to root)."""
    path = Path(tempfile.mkdtemp(prefix="arcmax-slurm-"))
    path.chmod(0o755)
    return path


def start_cluster(state: Path, accounting: bool) -> Cluster:
    """Bring up a cluster in ``state``: skip the test where it cannot run (no SLURM, not
    root, or the cluster group's executor plugins missing), or fail it where it is required
    (see the module docstring); fail on any other error."""
    import importlib.util

    for plugin in ("snakemake_executor_plugin_slurm", "snakemake_executor_plugin_cluster_generic"):
        if importlib.util.find_spec(plugin) is None:  # the README's `uv run pytest` lacks them
            reason = f"{plugin} is not installed: uv sync --group cluster"
            if required := required_by():
                pytest.fail(f"{reason}; {required} is set, so the SLURM tests must run")
            pytest.skip(reason)
    began = time.monotonic()
    args = [str(UP), *(["--accounting"] if accounting else []), str(state)]
    done = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if done.returncode == CANNOT_RUN:
        reason = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else "unknown"
        if required := required_by():
            pytest.fail(f"{reason}; {required} is set, so the SLURM tests must run")
        pytest.skip(reason)
    if done.returncode != 0:
        pytest.fail(f"slurm_up.sh failed (exit {done.returncode}):\n{done.stderr[-4000:]}")
    cluster = Cluster(state, accounting, env=_env(state), up_seconds=time.monotonic() - began)
    cluster.node = subprocess.run(
        ["hostname", "-s"], capture_output=True, text=True, check=True
    ).stdout.strip()
    return cluster


def stop_cluster(cluster: Cluster) -> list[str]:
    """Take the cluster down; return slurm_down.sh's lines (one per daemon it stopped)."""
    done = subprocess.run([str(DOWN), str(cluster.state)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stderr.splitlines()


def remove_state(state: Path) -> None:
    """Delete a state folder once its cluster is down."""
    shutil.rmtree(state, ignore_errors=True)


def daemon_pids(state: Path) -> dict[str, int]:
    """The daemons slurm_up.sh started in ``state``: name -> PID, from its pid files."""
    return {
        p.stem: int(p.read_text())
        for p in sorted((state / "pids").glob("*.pid"))
        if not p.stem.endswith(".daemon")
    }
