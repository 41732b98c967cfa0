# Bookkeeping: config validation, the grid, wildcard constraints and the input functions.
# The logic lives in arcmax.study (tested on its own); this file binds it to the workflow.
import gc
import os
import sys

from arcmax.data.stale import stale_key, stale_outputs
from arcmax.models import MODEL_PATTERN
from arcmax.provenance import engine_id
from arcmax.study import (
    ConfigError,
    interpreter_path_problem,
    load_study,
    replace_grid,
    require_own_name,
    resolved_config,
    study_summary,
    take_overwrite,
    yaml_syntax_error,
)


def _load_study():
    """Validate the config; a bad value stops the run here, before any job, in one line.

    A study file's grid replaces the default one as a whole (never merged key by key); the
    study's size and grid, and the keys taken from config/config.yaml, are printed once to
    stderr by the main Snakemake process (also in a dry run), with any warning.
    """
    main = workflow.is_main_process

    def warn(message):
        if main:
            print(f"arcmax: warning: {message}", file=sys.stderr)

    # Snakemake has parsed the study files, keeping the last of a key given twice; refuse that
    # (config/config.yaml is checked by the Snakefile, before Snakemake reads it).  Once, in
    # the main process: its jobs run what it has checked.
    if main and (problem := interpreter_path_problem(sys.executable)):
        sys.exit(f"arcmax: {problem}")
    for path in (workflow.overwrite_configfiles or ()) if main else ():
        if problem := yaml_syntax_error(os.path.relpath(path)):
            sys.exit(f"arcmax: config error: {problem}")
    overlay = workflow.config_settings.overwrite_config
    try:
        overwrite = take_overwrite(config)
        inherited = replace_grid(config, overlay)
        study = load_study(
            config,
            schema=workflow.source_path("../schemas/config.schema.yaml"),
            sheet_schema=workflow.source_path("../schemas/grid_sheet.schema.yaml"),
            warn=warn,
        )
        # After the checks of its values: a study file's first error is its own.
        require_own_name(overlay, config.get("study"))
    except ConfigError as err:
        sys.exit(f"arcmax: config error: {err}")
    if main:
        sources = [os.path.relpath(f) for f in _study_files()]
        print(f"arcmax: {study_summary(study, inherited, sources)}", file=sys.stderr)
        _refuse_another_studys_folder(study, overwrite)
        _refuse_another_studys_targets(study)
    return study


def _study_files():
    """The config files of this run: the study files given, else config/config.yaml."""
    return workflow.overwrite_configfiles or workflow.configfiles


def _data_problems(study, foreign_only=False):
    """Where the Parquet files of the study's folder disagree with its config, one line
    each naming the file; with foreign_only, only the signs of another grid
    (arcmax.data.consistency)."""
    from pathlib import Path

    from arcmax import __version__
    from arcmax.data.consistency import StudyConsistency

    root = Path(study.root)
    check = StudyConsistency(resolved_config(study), __version__)
    for path in sorted(root.rglob("*.parquet")):
        name = path.relative_to(root).as_posix()
        if check.wants(name):
            check.add(name, path)
    return check.problems(foreign_only)


def _refuse_another_studys_targets(study):
    """Stop if a target or the --report file lies under another study's results/ folder:
    this run would write this study's files there (arcmax.data.ownership)."""
    from arcmax.data.ownership import command_line_paths, foreign_target, read_owner

    found = foreign_target(command_line_paths(sys.argv), study.name)
    if found is None:
        return
    target, other = found
    files = read_owner(f"results/{other}") or [f"<the study file of {other!r}>"]
    configs = " ".join(f"--configfile {f}" for f in files)
    sys.exit(
        f"arcmax: {target} belongs to study {other!r}, but this run's study is "
        f"{study.name!r} ({', '.join(os.path.relpath(f) for f in _study_files())}): "
        f"add {configs}, or name a path under {study.root}/."
    )


def _refuse_another_studys_folder(study, overwrite):
    """Stop before any job if results/<study>/ holds another study's results: this run
    would overwrite them, and its stale-output cleanup delete them (arcmax.data.ownership).
    """
    from arcmax.data.ownership import OVERWRITE_OPTION, owner_of, ownership_conflict

    conflict = ownership_conflict(
        study.root,
        owner_of(_study_files()),
        lambda: _data_problems(study, foreign_only=True),
    )
    if conflict and not overwrite:
        sys.exit(
            f"arcmax: refusing to write into {study.root}/: {conflict}. Give this study a "
            f"name of its own (study: <name> in its study file), or add {OVERWRITE_OPTION} "
            "to replace those results."
        )


# The grid's points and the tables below are millions of small objects at 10^6 points, all
# kept: the cyclic garbage collector would traverse them again and again as they are built
# (and as Snakemake builds its DAG over them), for nothing.  So it is off while they are
# built, and gc.freeze() then leaves them out of every later collection (the dry run of a
# 3.2 x 10^5-point study: 7.9 s against 10.0-10.8 s).
gc.disable()
STUDY = _load_study()


def _refuse_touch_over_other_data():
    """`--touch` marks outputs up to date without running a job: after restoring an archive
    of another config that would bless data that disagree with this one (the default target
    would then report "Nothing to be done" over them).  Check the study's Parquet files
    against the config first, and refuse naming each file."""
    if not os.path.isdir(RESULTS):
        return
    problems = _data_problems(STUDY)
    if problems:
        sys.exit(
            f"arcmax: refusing --touch: results/{STUDY.name} holds data that disagree with "
            "the config:\n  "
            + "\n  ".join(problems)
            + "\nRun without --touch (Snakemake recomputes what the config changed), or "
            "restore the archive with the config it was made with."
        )


RESULTS = STUDY.root
# Everything the input functions hand out is computed once here, per shard, never per point
# in a function that Snakemake calls per job: the DAG of a 10^5-point study builds in seconds.
SHARDS = STUDY.shards
EXPECTED = STUDY.expected_shards()
# The sweep jobs' files, which the fits, maxima and figures read; and the sweep files the
# study keeps (the same files unless keep_sweeps thins them: then the jobs' files are
# temporary, under results/<study>/temp/, and keep_sweeps.smk writes the kept ones).
SWEEPS = [STUDY.work_sweep_path(key) for key in SHARDS]
KEPT_SWEEPS = [STUDY.sweep_path(key) for key in STUDY.kept_shards]
SWEEP_OUTPUT = "results/{study}/sweeps/model={model}/shard-{shard}.parquet"
if STUDY.thins_sweeps:
    SWEEP_OUTPUT = temp(
        "results/{study}/temp/sweeps/model={model}/shard-{shard}.parquet"
    )
OPTIMA = [STUDY.optimum_path(key) for key in SHARDS]
MEDIA_SHARDS = sorted({STUDY.shard_of[pt] for pt in STUDY.media})
# A grid in beta: each point's configured beta (the data's beta column); empty otherwise.
BETA_OF = STUDY.beta_of
gc.freeze()
gc.enable()
# What computes the shards (arcmax.provenance): a param of sweep_shard, so that a new arcmax
# version or a change of the engine's code reruns the shards by itself; comments and
# docstrings do not.
ENGINE_ID = engine_id()
#: Cost of a point at 180 angles, seconds, for the runtime limit: sweep and both optima took
#: 0.02-0.04 s a point when this was set and take 2-3 ms now (benchmarks/pipeline.json); 0.06
#: is kept as a wide margin for slow or shared cluster nodes.  Memory: the
#: 708-856-point shards of the 10^5-point benchmark peaked at 277 MB (max_rss, with
#: arcmax.job.keep_freed_memory): the interpreter with numpy and pyarrow, plus the shard's
#: tables and the engine's work arrays (bounded by arcmax.data.compute.PAIRS_PER_CALL),
#: below 250 MB + ~1 kB a point-angle (394 MB for 800 points at 180 angles).
SECONDS_PER_POINT_ANGLE = 0.06 / 180
MB_PER_POINT_ANGLE = 0.001
#: A cluster's memory limit covers the whole job step: besides the script, the Snakemake
#: process that runs it there (about 170 MB).  SLURM killed a 9-value shard job at 286 MB
#: against a 250 MB limit (tests/test_slurm_*.py, memory sampled every second).
JOB_STEP_MB = 250


wildcard_constraints:
    study=STUDY.name,
    model=MODEL_PATTERN,
    shard=r"[0-9]{4}",


def _shard(wildcards):
    key = (wildcards.model, wildcards.shard)
    if key not in SHARDS:
        raise ValueError(
            f"model={key[0]}/shard-{key[1]} is not a shard of {STUDY.name!r}"
        )
    return SHARDS[key]


def get_shard_points(wildcards):
    """The shard's points as [n, v0, p] (a param, so a changed point reruns its shard), with
    the configured beta as a fourth value where the grid is in beta (the data's beta column:
    the point's n was derived from it and rounded, so n v0^p / g is not it to the bit).
    """
    if BETA_OF:
        return [[pt.n, pt.v0, pt.p, BETA_OF[pt]] for pt in _shard(wildcards)]
    return [[pt.n, pt.v0, pt.p] for pt in _shard(wildcards)]


def get_kept_points(wildcards):
    """The kept points of a shard (rule keep_sweeps) as [n, v0, p], in the shard's order."""
    key = (wildcards.model, wildcards.shard)
    return [[pt.n, pt.v0, pt.p] for pt in STUDY.kept_shards[key]]


def get_shard_mem_mb(wildcards):
    """Memory of a shard job, MB: the interpreter plus its tables, and the job step's
    Snakemake (JOB_STEP_MB)."""
    return (
        250
        + JOB_STEP_MB
        + int(MB_PER_POINT_ANGLE * len(_shard(wildcards)) * len(STUDY.angles_deg))
    )


def get_shard_runtime(wildcards):
    """Wall-time limit of a shard job, minutes: its measured cost with a margin of 3."""
    cost = SECONDS_PER_POINT_ANGLE * len(_shard(wildcards)) * len(STUDY.angles_deg)
    return max(5, int(3 * cost / 60) + 1)


def get_angles_deg(wildcards):
    """The swept angles, degrees."""
    return list(STUDY.angles_deg)


def get_sweeps(wildcards):
    """Every sweep shard of the study, in shard order."""
    return SWEEPS


def get_optima(wildcards):
    """Every optima shard of the study, in the order of get_sweeps."""
    return OPTIMA


def get_expected(wildcards):
    """What each shard must hold (by sweep path): checked by every study-wide job."""
    return EXPECTED


def get_media(wildcards):
    """The points of the single-point figures (Figs. 2-7, 9), as dicts."""
    return [
        {"model": pt.model, "n": pt.n, "v0": pt.v0, "p": pt.p} for pt in STUDY.media
    ]


def get_media_sweeps(wildcards):
    """The shards holding the points of the single-point figures."""
    return [STUDY.work_sweep_path(key) for key in MEDIA_SHARDS]


def get_media_optima(wildcards):
    """The optima shards of the single-point figures."""
    return [STUDY.optimum_path(key) for key in MEDIA_SHARDS]


def get_media_expected(wildcards):
    """What the shards of the single-point figures must hold."""
    return {path: EXPECTED[path] for path in get_media_sweeps(wildcards)}


def get_summary_stems(wildcards):
    """The stems of the summary figures: exactly what plot_summary draws."""
    return STUDY.figure_stems()["plot_summary"]


def get_fit_degrees(wildcards):
    """The fitted polynomial degrees."""
    return list(STUDY.fit_degrees)


def get_resolved_config(wildcards):
    """The config as run, for the archive."""
    return resolved_config(STUDY)


def get_workflow_sources(wildcards):
    """What it takes to run the study again, archived under source/
    (arcmax.data.archive.source_files), relative to the working directory, so that a moved or
    copied project records the same inputs.  Taken from the project that holds this workflow
    (ARCMAX_ROOT, workflow/Snakefile), not from the Snakefile that runs it: used as a module,
    that is the host's.  An input function: the folders are listed only where the archive is
    built, not each time a job reads the workflow."""
    from arcmax.data.archive import source_files

    if ARCMAX_ROOT is None:
        raise ValueError(
            "the archive copies the workflow's source from disk, and this workflow is read "
            "from a remote source: use it from a local clone to build archives"
        )
    sheet = STUDY.config.get("grid_sheet")
    return [os.path.relpath(path) for path in source_files(ARCMAX_ROOT, sheet)]


def get_archive_inputs(wildcards):
    """Every result file of the study: what the archive holds."""
    return {
        "sweeps": KEPT_SWEEPS,
        "optima": OPTIMA,
        "fits": [f"{RESULTS}/fits/fits.parquet", f"{RESULTS}/fits/fits.csv"],
        "maxima": [
            f"{RESULTS}/maxima.parquet",
            f"{RESULTS}/maxima.csv",
            f"{RESULTS}/maxima.html",  # the report's table: a restored study reports too
        ],
        "figures": STUDY.figure_paths(),
        "findings": get_findings(),
    }


from arcmax.science.findings import GENERAL_FILES, STUDY_FILES as STUDY_FINDINGS

#: The shared cache of the general findings, one folder per arcmax version and inputs
#: (arcmax.science.findings.cached_general); outside every study's folder, so no study's
#: stale-output cleanup touches it.
SHARED_FINDINGS = "results/_shared/findings"


def get_findings():
    """The Findings section of the study, made by the findings rules: text, tables, figures."""
    return [f"{RESULTS}/findings/{name}" for name in (*GENERAL_FILES, *STUDY_FINDINGS)]


def get_final_targets():
    """What `snakemake` builds by default: sweeps, fits, maxima, figures and findings, and
    the removal of the stale files found when the workflow was read, if there are any (rule
    remove_stale_outputs; none is the common case, and then no job is spent on it)."""
    stale = (
        [f"logs/{STUDY.name}/stale_outputs/{STALE_KEY}.txt"] if STALE_OUTPUTS else []
    )
    return [
        *KEPT_SWEEPS,
        *OPTIMA,
        f"{RESULTS}/fits/fits.parquet",
        f"{RESULTS}/maxima.parquet",
        *STUDY.figure_paths(),
        *get_findings(),
        *stale,
    ]


def current_outputs():
    """Every file the current grid puts under results/<study>/sweeps, optima and figures."""
    return {*KEPT_SWEEPS, *OPTIMA, *STUDY.figure_paths()}


def _claim_study_folder():
    """Record this run's study files as the owner of results/<study>/ (checked at parse
    time by _refuse_another_studys_folder): only a run of the same files cleans it."""
    from arcmax.data.ownership import claim, owner_of

    claim(RESULTS, owner_of(_study_files()))


def _remove_stale(listed=None, record=None):
    """Delete the files of the study folder that the current grid does not make (only the
    listed ones, if given), and record them in logs/<study>/stale_outputs/<key>.txt: the
    remove_stale_outputs rule's output (record), else a new record if any were removed.
    """
    from pathlib import Path

    from arcmax.data.stale import remove_stale_outputs

    removed = remove_stale_outputs(RESULTS, current_outputs(), listed)
    folder = Path(f"logs/{STUDY.name}/stale_outputs")
    folder.mkdir(parents=True, exist_ok=True)
    if record is None and not removed:
        return
    record = Path(record or folder / f"{stale_key(removed)}.txt")
    record.write_text("".join(f"removed stale {path}\n" for path in removed))
    for old in folder.glob("*.txt"):  # the records of earlier removals
        if old.stem != record.stem:
            old.unlink()
    if removed:
        print(
            f"arcmax: removed {len(removed)} stale file(s) of results/{STUDY.name} that the "
            f"current grid does not produce (listed in {record})",
            file=sys.stderr,
        )


def print_where_results():
    """The run's last line of our own: where the results are, and how to make the report
    (with the study's --configfile, so that the report is of this study)."""
    files = workflow.overwrite_configfiles or ()
    configs = "".join(f" --configfile {os.path.relpath(path)}" for path in files)
    print(
        f"arcmax: results in {RESULTS}/; report: snakemake --report "
        f"{RESULTS}/report.html{configs}",
        file=sys.stderr,
    )


def get_report_figures(rule):
    """The PNG figures of a plotting rule, each marked for the report.

    Label and caption come from the figure table, arcmax.figures: the entry reads
    "Figure 05: arc length against launch angle, linear drag" (two digits, so that the
    report's entries, sorted as text, come in figure order), in the subcategory
    "Figures 5-7, 9: arc length".
    """
    from pathlib import PurePosixPath

    from snakemake.io import report as for_report

    from arcmax.figures import caption_file, report_label, report_subcategory

    return [
        for_report(
            path,
            caption=f"../report/{caption_file(PurePosixPath(path).stem)}",
            category="Figures",
            subcategory=report_subcategory(rule),
            labels={"figure": report_label(PurePosixPath(path).stem)},
        )
        for path in STUDY.figure_paths(rule, ext=("png",), root="results/{study}")
    ]


def get_pdf_figures(rule):
    """The PDF figures of a plotting rule."""
    return STUDY.figure_paths(rule, ext=("pdf",), root="results/{study}")
