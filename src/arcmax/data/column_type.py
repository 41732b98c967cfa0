"""What a dataset column is: name, Arrow dtype, unit and meaning (:class:`Column`), in a sweep
and at the optimum."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Column:
    """A dataset column.

    Attributes
    ----------
    name : str
        The column name in every file (Parquet and CSV).
    dtype : str
        Its Arrow type name (``double``, ``int64``, ``string``): the type the files hold.
    unit : str
        Its unit (``-`` for none), as the data card and the RO-Crate's ``unitText`` print it.
    description : str
        What it holds; for a flight quantity, its meaning in a sweep (one value per angle).
    at_optimum : str or None
        The meaning of a flight quantity in the optimum tables (optima, maxima, fits), where
        it is the value at the refined optimum; None when :attr:`description` serves both.
    """

    name: str
    dtype: str
    unit: str
    description: str
    at_optimum: str | None = None

    def meaning(self, table: str) -> str:
        """The description of this column in a table kind (``sweeps``, ``optima``, ...)."""
        if table == "sweeps" or self.at_optimum is None:
            return self.description
        return self.at_optimum


def column_table(*columns: Column) -> dict[str, Column]:
    """Columns by name."""
    return {c.name: c for c in columns}
