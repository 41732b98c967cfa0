"""What a shard's numbers depend on: the arcmax version and a digest of the engine's code.

The workflow puts :func:`engine_id` among the ``sweep_shard`` rule's params, so that Snakemake
reruns the shards by itself when the code that computes them changes (its ``params`` rerun
trigger) and not when only a comment or a docstring does.  The digest is over the modules'
syntax trees with docstrings removed (comments never reach the tree), read from the
package's own location, whichever project or module imports it.  Standard library only: the
Snakemake process computes it while it parses the workflow.  Parsing the ~150 kB of code
takes ~0.3 s, so the digest is cached under the files' raw SHA-256 (1 ms) in the package's
``__pycache__`` folder, when that can be written.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
from pathlib import Path

#: The modules whose code computes a shard's values, relative to the package folder: the
#: engine and its core, the public API's batched optimum and its checks, the models table and
#: the shard job.  Figures, tables and the workflow's bookkeeping are left out: they run
#: after the shards and are rerun from them.
ENGINE_SOURCES = (
    "core",
    "engine.py",
    "api.py",
    "params.py",
    "models.py",
    "data/compute.py",
    "shard_job.py",
)

PACKAGE = Path(__file__).resolve().parent


def _without_docstrings(tree: ast.AST) -> ast.AST:
    """``tree`` with the docstring of every module, class and function removed, in place."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                if isinstance(body[0].value.value, str):
                    node.body = body[1:] or [ast.Pass()]
    return tree


def _files(paths: list[Path]) -> list[Path]:
    """The Python files of ``paths`` (folders: every ``*.py`` below them), sorted."""
    return sorted(
        file
        for path in paths
        for file in (sorted(path.rglob("*.py")) if path.is_dir() else [path])
    )


def code_digest(paths: list[Path], root: Path) -> str:
    """SHA-256 of the syntax trees of the Python files ``paths`` (folders: every ``*.py``
    below them), by their path relative to ``root``: comments, docstrings, blank lines and
    formatting do not change it; any change to the code does."""
    digest = hashlib.sha256()
    for file in _files(paths):
        tree = _without_docstrings(ast.parse(file.read_bytes(), filename=str(file)))
        digest.update(file.relative_to(root).as_posix().encode() + b"\0")
        digest.update(ast.dump(tree, annotate_fields=False).encode() + b"\0")
    return digest.hexdigest()


def _raw_digest(paths: list[Path], root: Path) -> str:
    """SHA-256 of the files' names and bytes: the cache key of :func:`code_digest`."""
    digest = hashlib.sha256()
    for file in _files(paths):
        digest.update(file.relative_to(root).as_posix().encode() + b"\0")
        digest.update(hashlib.sha256(file.read_bytes()).digest())
    return digest.hexdigest()


def engine_digest(package: Path = PACKAGE) -> str:
    """:func:`code_digest` of :data:`ENGINE_SOURCES` in the package folder ``package``.

    Cached in ``<package>/__pycache__/arcmax-engine-digest.json`` under the files' raw
    digest: a cache entry is only ever used for the exact bytes it was computed from.
    """
    paths = [package / name for name in ENGINE_SOURCES]
    key = _raw_digest(paths, package)
    cache = package / "__pycache__" / "arcmax-engine-digest.json"
    try:
        cached = json.loads(cache.read_text(encoding="utf-8"))
        if cached.get("raw") == key:
            return str(cached["digest"])
    except (OSError, ValueError, AttributeError, KeyError):
        pass
    value = code_digest(paths, package)
    try:
        cache.parent.mkdir(exist_ok=True)
        partial = cache.with_name(f"{cache.name}.{os.getpid()}.tmp")
        partial.write_text(json.dumps({"raw": key, "digest": value}), encoding="utf-8")
        os.replace(partial, cache)
    except OSError:  # a read-only installation: computed each time
        pass
    return value


def engine_id() -> str:
    """``"arcmax <version>, engine <digest>"``: what the shards were computed by.

    The version is the one each shard records in its metadata (and every study-wide job
    checks): a changed version reruns the shards, so that no shard of another version is
    left behind for those checks to refuse.
    """
    from arcmax import __version__

    return f"arcmax {__version__}, engine {engine_digest()[:16]}"
