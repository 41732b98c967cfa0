"""The time a reproducible build records: ``SOURCE_DATE_EPOCH`` (reproducible-builds.org),
when it is set, as the crate's publication date and the run's end time."""

from __future__ import annotations

import os
from collections.abc import Mapping
from datetime import UTC, datetime


def iso_time(epoch: int) -> str:
    """``epoch`` (seconds since 1970, UTC) in ISO 8601 with offset: 2024-01-01T00:00:00+00:00."""
    return datetime.fromtimestamp(epoch, UTC).isoformat()


def source_date_epoch(environ: Mapping[str, str] | None = None) -> int | None:
    """``SOURCE_DATE_EPOCH`` as an integer, None when unset or empty.

    Raises
    ------
    ValueError
        When it is set but not a non-negative integer (reproducible-builds.org's definition).
    """
    value = (os.environ if environ is None else environ).get("SOURCE_DATE_EPOCH", "").strip()
    if not value:
        return None
    if not value.isdigit():
        raise ValueError(
            f"SOURCE_DATE_EPOCH = {value!r}: must be a non-negative integer (seconds since 1970)"
        )
    return int(value)
