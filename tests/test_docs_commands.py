"""The Snakemake commands that the README and the documentation give run as written.

Snakemake's ``--configfile`` takes every word after it, up to the next option, as a config
file: ``--configfile study.yaml archive`` reads a config file named ``archive`` and ends in a
FileNotFoundError before the workflow is read.  Every documented command names its targets
before ``--configfile`` (or after another option).
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PAGES = [
    REPO / "README.md",
    REPO / "workflow" / "README.md",
    REPO / "config" / "README.md",
    *sorted((REPO / "docs").glob("**/*.md")),
]
CONFIG_FILE = re.compile(r"(\.ya?ml|<[^>]+>|\{[^}]+\})$")


def _commands(text: str) -> list[str]:
    """Shell lines that run snakemake, with their backslash continuations joined."""
    joined = re.sub(r"\\\n\s*", " ", text)
    out = []
    for line in joined.splitlines():
        line = line.split(" #", 1)[0]
        for part in re.findall(r"`([^`]*snakemake[^`]*)`", line) or [line]:
            if "snakemake" in part and "--configfile" in part:
                out.append(part.strip())
    return out


def test_documented_commands_name_targets_before_configfile() -> None:
    wrong = []
    checked = 0
    for page in PAGES:
        if "_build" in page.parts:
            continue
        for command in _commands(page.read_text(encoding="utf-8")):
            try:
                words = shlex.split(command)
            except ValueError:
                continue
            checked += 1
            for i, word in enumerate(words):
                if word != "--configfile":
                    continue
                for value in words[i + 1 :]:
                    if value.startswith("-"):
                        break
                    if not CONFIG_FILE.search(value):
                        wrong.append(f"{page.relative_to(REPO)}: {command!r}: {value!r}")
    assert checked >= 5
    assert not wrong, wrong
