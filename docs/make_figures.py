"""Make the figure images of the documentation: ``docs/_static/figures/<key>.png``.

Run as ``uv run python docs/make_figures.py`` from the repository's top folder.  It runs the
paper study (``results/paper/``) and a small power-law study (``results/docsfigs/``: p = 0.5,
1.5 and 3, five drag numbers from 1e-2 to 1e2), the smallest that draws the figures the
paper study does not (the power-law trajectories and arc lengths, and the theta*(p, beta)
map), then saves one image per entry of :data:`arcmax.figures.FIGURES`, 900 pixels wide with a
256-colour palette (about 60 kB each).  The docs build fails when an entry has no image.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

from arcmax.figures import FIGURES

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "docs" / "_static" / "figures"
POWER_STUDY = """\
study: docsfigs
grid:
  model: [power]
  p: [0.5, 1.5, 3.0]
  beta: {start: 1.0e-2, stop: 100.0, num: 5, scale: log}
  v0: [1.0]
"""
WIDTH = 900


def run(*configfile: str) -> None:
    command = ["snakemake", "--cores", "2", *(["--configfile", *configfile] if configfile else [])]
    subprocess.run(command, cwd=REPO, check=True)


def main() -> int:
    run()
    with tempfile.TemporaryDirectory() as tmp:
        config = Path(tmp) / "docsfigs.yaml"
        config.write_text(POWER_STUDY)
        run(str(config))
    OUT.mkdir(parents=True, exist_ok=True)
    for fig in FIGURES:
        candidates = [
            path
            for study in ("paper", "docsfigs")
            for path in sorted((REPO / "results" / study / "figures").glob("*.png"))
            if fig.matches(path.stem)
        ]
        if not candidates:
            print(f"no image for {fig.key}", file=sys.stderr)
            return 1
        image = Image.open(candidates[0]).convert("RGB")
        height = round(image.height * WIDTH / image.width)
        image = image.resize((WIDTH, height), Image.LANCZOS).quantize(colors=256)
        image.save(OUT / f"{fig.key}.png", optimize=True)
        print(f"{fig.key}: {candidates[0].relative_to(REPO)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
