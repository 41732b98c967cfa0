"""``arcmax check-config``: a study config validated as the pipeline would validate it."""

from __future__ import annotations

import sys
from pathlib import Path

#: The default study's config, onto which Snakemake merges a --configfile.
DEFAULT_CONFIG = "config/config.yaml"
_SCHEMAS = ("workflow/schemas/config.schema.yaml", "workflow/schemas/grid_sheet.schema.yaml")


def check_config(path: str) -> str:
    """Validate the study config ``path`` as the pipeline would; return its summary line.

    The file is merged onto :data:`DEFAULT_CONFIG` the way ``snakemake --configfile`` merges
    it (a study file's grid replacing the default grid as a whole), then checked by
    :func:`arcmax.study.load_study`.  Raises ValueError with file and line for a YAML syntax
    error, or the one-line config error.
    """
    import copy

    import yaml
    from snakemake.utils import update_config

    from arcmax.study import (
        ConfigError,
        load_study,
        replace_grid,
        study_summary,
        yaml_syntax_error,
    )

    for name in (*_SCHEMAS, DEFAULT_CONFIG):
        if not Path(name).is_file():
            raise ValueError(f"check-config: {name} not found; run it from the repository root")
    for name in dict.fromkeys((DEFAULT_CONFIG, path)):
        problem = yaml_syntax_error(name)
        if problem:
            raise ValueError(problem)
    with open(DEFAULT_CONFIG, encoding="utf-8") as fh:
        config = yaml.safe_load(fh) or {}
    overlay: dict = {}
    if Path(path).resolve() != Path(DEFAULT_CONFIG).resolve():
        with open(path, encoding="utf-8") as fh:
            overlay = yaml.safe_load(fh) or {}
        if not isinstance(overlay, dict):
            raise ValueError(f"{path}: a config must be a mapping of keys at top level")
        update_config(config, copy.deepcopy(overlay))
    inherited = replace_grid(config, overlay)
    try:
        study = load_study(
            config,
            schema=_SCHEMAS[0],
            sheet_schema=_SCHEMAS[1],
            warn=lambda message: print(f"arcmax: warning: {message}", file=sys.stderr),
        )
    except ConfigError as err:
        raise ValueError(f"config error: {err}") from None
    return study_summary(study, inherited, [path])
