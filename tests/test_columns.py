"""The column table (arcmax.data.columns) against what the files hold and what documents them.

Strength 1 (exact): every column the pipeline writes has one entry, with the file's dtype, and
the data card and the RO-Crate describe every column from that entry.
"""

import pyarrow as pa
import pytest

from arcmax.data import columns
from arcmax.data.compute import compute_shard
from arcmax.data.datacard import data_card
from arcmax.data.file_entities import column_description
from arcmax.data.study_tables import fit_table, maxima_table
from arcmax.study import make_point

DEGREES = [2, 3]
ANGLES = [10.0, 30.0, 45.0, 60.0, 80.0]


@pytest.fixture(scope="module")
def tables() -> dict[str, pa.Schema]:
    points = [make_point("linear", 1.0, 1.0, None), make_point("linear", 0.5, 2.0, None)]
    sweep, optima = compute_shard("linear", "0000", points, 1.0, ANGLES)
    count, nang = len(points), len(ANGLES)
    arrays = {
        name: sweep.column(name).to_numpy().reshape(count, nang) for name in sweep.schema.names
    }
    best = {name: optima.column(name).to_numpy() for name in optima.schema.names}
    shards = [(points, arrays, best)]
    return {
        "sweeps": sweep.schema,
        "optima": optima.schema,
        "maxima": pa.Schema.from_pandas(maxima_table(iter(shards), DEGREES), preserve_index=False),
        "fits": pa.Schema.from_pandas(fit_table(shards, DEGREES), preserve_index=False),
    }


def test_every_written_column_is_in_the_table_with_its_dtype(tables) -> None:
    wanted = {
        "sweeps": list(columns.SWEEP_SHARD_COLUMNS),
        "optima": list(columns.OPTIMA_SHARD_COLUMNS),
        "maxima": columns.maxima_columns(DEGREES),
        "fits": columns.fit_columns(DEGREES),
    }
    for table, schema in tables.items():
        assert schema.names == wanted[table], table
        for field in schema:
            entry = columns.column(field.name)
            assert entry is not None, (table, field.name)
            text = pa.types.is_string(field.type) or pa.types.is_large_string(field.type)
            dtype = "string" if text else str(field.type)
            assert dtype == entry.dtype, (table, field.name, field.type)


def test_the_data_card_and_the_crate_describe_every_column(tables) -> None:
    config = {
        "study": "s",
        "resolved": {"points": [{"model": "linear"}], "angles_deg": ANGLES},
        "fit": {"degrees": DEGREES},
        "g": 1.0,
    }
    card = data_card(config, {"arcmax": "0"})
    for table, schema in tables.items():
        for name in schema.names:
            entry = columns.column(name)
            assert f"| `{name}` | {entry.unit} | {entry.meaning(table)} |" in card or (
                name in ("model", *columns.PARAMETER_COLUMNS) and table != "maxima"
            ), (table, name)
            assert column_description(table, name) == (entry.unit, entry.meaning(table))
    assert column_description("maxima", "no_such_column") == (None, "undocumented column")


def test_parquet_fields_carry_unit_and_description_from_the_table(tables, tmp_path) -> None:
    """Shards get them from compute_shard, maxima and fits from io.write_table(fields=...)."""
    import pandas as pd
    import pyarrow.parquet as pq

    from arcmax.io import write_table

    schemas = dict(tables)
    for kind in ("maxima", "fits"):
        frame = pd.DataFrame({name: [1.0] for name in tables[kind].names})
        path = tmp_path / f"{kind}.parquet"
        write_table(frame, path, fields=columns.field_metadata(kind, frame.columns))
        schemas[kind] = pq.read_schema(path)
    for kind, schema in schemas.items():
        for field in schema:
            unit, description = columns.describe(kind, field.name)
            assert field.metadata == {
                b"unit": unit.encode(),
                b"description": description.encode(),
            }, (kind, field.name)


def test_maxima_and_fit_jobs_read_only_their_columns_with_the_same_tables(tmp_path) -> None:
    """The maxima and fit jobs read a shard's checked columns and their own (Parquet decodes
    nothing else) and build the same tables, value for value, as from the whole shard."""
    import pandas as pd

    from arcmax.data.compute import write_shard
    from arcmax.data.shards import CHECKED_COLUMNS, iter_shards
    from arcmax.data.study_tables import FIT_SWEEP_COLUMNS, MAXIMA_SWEEP_COLUMNS
    from arcmax.study import points_digest

    points = [make_point("power", n, 1.0, p) for n in (0.1, 3.0) for p in (0.5, 2.5)]
    sweep_path, optima_path = tmp_path / "sweep.parquet", tmp_path / "optima.parquet"
    write_shard("power", "0000", points, 1.0, ANGLES, sweep_path, optima_path)
    expected = {
        str(sweep_path): {
            "model": "power",
            "shard": "0000",
            "points": len(points),
            "points_sha256": points_digest(points),
        }
    }

    def shards(cols):
        return iter_shards([str(sweep_path)], [str(optima_path)], expected, 1.0, ANGLES, cols)

    for cols, build in ((MAXIMA_SWEEP_COLUMNS, maxima_table), (FIT_SWEEP_COLUMNS, fit_table)):
        ((_, sweep, _),) = list(shards(cols))
        assert set(sweep) == {*cols, *CHECKED_COLUMNS}
        got, want = build(shards(cols), DEGREES), build(shards(None), DEGREES)
        pd.testing.assert_frame_equal(got, want, check_exact=True)
