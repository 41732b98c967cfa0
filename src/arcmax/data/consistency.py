"""Whether a study's files agree with its config: for the archive build and ``arcmax verify``."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from arcmax.study import angles_digest, canonical_number, kept_points, make_point, point_key


class StudyConsistency:
    """Check that a study's files agree with its config: the archive build and ``verify``.

    Feed it the resolved config (:meth:`set_config`, or ``config.yaml`` through :meth:`add`)
    and each shard file and ``maxima.parquet`` (:meth:`add`, by path relative to the study
    folder, with the file's path or bytes); :meth:`problems` then lists every disagreement,
    one line naming the file: a shard whose ``g``, angle grid, model or arcmax version is not
    the config's, points that no shard or several hold, points of no grid point, maxima rows
    on another ``g``, a shard whose row count is not its points' (times the angles, for a
    sweep) or whose id is not its file name's.  Only file footers and five maxima columns are
    read: bounded memory.  With ``read_data`` (the archive build and ``verify``) every shard
    is also decoded whole, one at a time, so that a shard whose pages cannot be read (its
    footer intact) is reported rather than archived or passed.
    """

    def __init__(
        self,
        config: Mapping[str, Any] | None = None,
        version: str | None = None,
        read_data: bool = False,
    ):
        self.config: Mapping[str, Any] | None = None
        self.version = version
        self.read_data = read_data
        self.metas: dict[str, dict[str, str]] = {}
        self.maxima: dict[str, list[Any]] | None = None
        self.rows: dict[str, int] = {}
        self.read_errors: list[str] = []
        if config is not None:
            self.set_config(config)

    def set_config(self, config: Mapping[str, Any]) -> None:
        """The resolved config (:func:`arcmax.study.resolved_config`)."""
        self.config = config

    @staticmethod
    def wants(name: str) -> bool:
        """Whether :meth:`add` needs the file at ``name`` (relative to the study folder)."""
        return name in ("config.yaml", "maxima.parquet") or (
            name.startswith(("sweeps/", "optima/")) and name.endswith(".parquet")
        )

    def add(self, name: str, source: str | os.PathLike[str] | bytes) -> None:
        """Take in one file: ``name`` relative to the study folder, ``source`` path or bytes."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        data = pa.BufferReader(source) if isinstance(source, bytes) else source
        try:
            if name == "config.yaml":
                import yaml

                raw = source if isinstance(source, bytes) else Path(source).read_bytes()
                loaded = yaml.safe_load(raw)
                if not isinstance(loaded, Mapping):
                    raise ValueError("not a mapping")
                self.set_config(loaded)
            elif name == "maxima.parquet":
                columns = ["model", "n", "v0", "p", "g"]
                table = pq.read_table(data, columns=None if self.read_data else columns)
                table = table.select(columns)
                self.maxima = {c: table.column(c).to_pylist() for c in table.column_names}
            else:
                with pq.ParquetFile(data) as shard:  # opened once for footer and pages
                    footer = shard.metadata  # schema metadata and rows
                    self.metas[name] = {
                        k.decode()[len("arcmax.") :]: v.decode()
                        for k, v in (footer.metadata or {}).items()
                        if k.startswith(b"arcmax.")
                    }
                    self.rows[name] = footer.num_rows
                    if self.read_data:  # every page decoded (and dropped): readable too
                        shard.read(use_threads=False)
        except Exception as err:  # any unreadable file is a reported problem
            self.read_errors.append(f"{name}: unreadable ({type(err).__name__}: {err})")

    def problems(self, foreign_only: bool = False) -> list[str]:
        """Every disagreement between the files and the config, one line each.

        With ``foreign_only``, only the signs that the files were made by another grid: a
        ``g`` or angle grid not the config's, points outside its grid, maxima rows of other
        points; not the versions, missing points or row counts of the config's own grid, nor
        a file that cannot be read (a write cut short, or a stray file: no other study's
        data can be lost in it).
        """
        out = [] if foreign_only else list(self.read_errors)
        config = self.config
        if config is None:
            if not self.metas and self.maxima is None:
                return out  # no study data: nothing to check against a config
            return [*out, "config.yaml: missing; cannot check the data against the config"]
        try:
            g = canonical_number(float(config["g"]))
            resolved = config["resolved"]
            angles = angles_digest(float(a) for a in resolved["angles_deg"])
            ordered = [
                point_key(make_point(pt["model"], pt["n"], pt["v0"], pt["p"]))
                for pt in resolved["points"]
            ]
            grid = set(ordered)
            # The points whose sweeps the study keeps (config key keep_sweeps).
            kept = set(kept_points(ordered, int(config.get("keep_sweeps", 1))))
        except (KeyError, TypeError, ValueError) as err:
            return [*out, f"config.yaml: not a resolved arcmax config ({err})"]
        holders: dict[str, dict[str, list[str]]] = {"sweeps": {}, "optima": {}}
        versions = set()
        for name, meta in sorted(self.metas.items()):
            wrong = self._shard_problems(name, meta, g, angles, grid, holders, foreign_only)
            versions.add(meta.get("version"))
            if wrong:
                out.append(f"{name}: " + "; ".join(dict.fromkeys(wrong)))
        if self.version is None and len(versions) > 1 and not foreign_only:
            out.append(
                f"shards were made by several arcmax versions: {sorted(map(str, versions))}"
            )
        for table, held in holders.items():
            wanted = kept if table == "sweeps" else grid
            missing = [] if foreign_only else sorted(wanted - set(held))
            if missing:
                out.append(
                    f"{table}/: no shard holds {len(missing)} point(s) of the config's grid, "
                    f"e.g. {missing[0]}"
                )
            twice = sorted(k for k, names in held.items() if len(names) > 1)
            if twice:
                out.append(
                    f"{table}/: {twice[0]} is held by several shards: {', '.join(held[twice[0]])}"
                )
        if self.maxima is not None:
            out += self._maxima_problems(g, grid, foreign_only)
        return out

    def _shard_problems(
        self,
        name: str,
        meta: Mapping[str, str],
        g: str,
        angles: str,
        grid: set[str],
        holders: dict[str, dict[str, list[str]]],
        foreign_only: bool,
    ) -> list[str]:
        """What is wrong with one shard's metadata; records the points it holds."""
        resolved = self.config["resolved"]  # type: ignore[index]
        table = name.split("/", 1)[0]
        model = name.split("/")[1].removeprefix("model=") if name.count("/") >= 2 else "?"
        wrong = []
        if meta.get("g") != g:
            wrong.append(f"g = {meta.get('g')} but the config has g = {g}")
        if meta.get("angles_sha256") != angles:
            wrong.append(
                f"angle grid {meta.get('angles_first')}..{meta.get('angles_last')} "
                f"({meta.get('angles_count')} angles) is not the config's "
                f"{resolved['angles_deg'][0]}..{resolved['angles_deg'][-1]} "
                f"({len(resolved['angles_deg'])} angles)"
            )
        if meta.get("table") != table or meta.get("model") != model:
            wrong.append(f"holds table {meta.get('table')!r} of model {meta.get('model')!r}")
        if foreign_only:
            pass
        elif self.version is not None and meta.get("version") != self.version:
            wrong.append(f"made by arcmax {meta.get('version')}, not {self.version}")
        try:
            keys = json.loads(meta.get("points", "null"))
            if not isinstance(keys, list):
                raise TypeError("no point list")
        except (ValueError, TypeError) as err:
            wrong.append(f"no readable point list ({err})")
            keys = []
        ident = name.rsplit("/", 1)[-1].removeprefix("shard-").removesuffix(".parquet")
        if meta.get("shard") != ident:
            wrong.append(f"is named shard {ident} but holds shard {meta.get('shard')}")
        per_point = len(resolved["angles_deg"]) if table == "sweeps" else 1
        rows = None if foreign_only else self.rows.get(name)
        if rows is not None and rows != len(keys) * per_point:
            wrong.append(
                f"has {rows} rows where its {len(keys)} points make {len(keys) * per_point}"
            )
        for key in keys:
            holders[table].setdefault(str(key), []).append(name)
            if str(key) not in grid:
                wrong.append(f"holds {key}, which is not a point of the config's grid")
            elif not str(key).startswith(f"{model}/"):
                wrong.append(f"holds {key} of another model")
        return wrong

    def _maxima_problems(self, g: str, grid: set[str], foreign_only: bool) -> list[str]:
        """Whether the maxima table's rows are the config's grid points, at its ``g``."""
        out = []
        rows = self.maxima
        keys = [
            point_key(make_point(m, n, v0, p))
            for m, n, v0, p in zip(rows["model"], rows["n"], rows["v0"], rows["p"], strict=True)
        ]
        if (
            (not set(keys) <= grid)
            if foreign_only
            else (set(keys) != grid or len(keys) != len(grid))
        ):
            out.append(
                f"maxima.parquet: its {len(keys)} rows are not the config's "
                f"{len(grid)} grid points"
            )
        other_g = sorted({canonical_number(x) for x in rows["g"]} - {g})
        if other_g:
            out.append(f"maxima.parquet: rows with g = {other_g[0]}, the config has g = {g}")
        return out
