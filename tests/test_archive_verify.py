"""arcmax.data.verify.verify_archive on archives that are malformed by construction: its
problems are plain strings, never an exception."""

from __future__ import annotations

import gzip
import io
import json
import tarfile
from pathlib import Path

from arcmax.data.verify import verify_archive


def test_verify_reports_a_deeply_nested_manifest(tmp_path: Path) -> None:
    manifest = ("[" * 100_000 + "]" * 100_000).encode()
    raw = io.BytesIO()
    with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as gz:
        with tarfile.open(fileobj=gz, mode="w") as tar:
            info = tarfile.TarInfo("s/manifest.json")
            info.size = len(manifest)
            tar.addfile(info, io.BytesIO(manifest))
    path = tmp_path / "s.tar.gz"
    path.write_bytes(raw.getvalue())
    problems = verify_archive(path)
    assert any("unreadable manifest" in p for p in problems), problems
    assert json.dumps(problems)  # plain strings, no exception escaped
