# Stale outputs: after every run, results/<study>/sweeps, optima and figures hold exactly the
# current grid's files.  Anything else there (a removed model's shards, shards re-cut when a
# model's point count crossed a power of two, the old per-point layout, figures of removed
# media, a file put there by hand) is deleted by the rule below and listed in
# logs/<study>/stale_outputs/<key>.txt and on stderr: by the onsuccess hook (workflow/rules/
# hooks.smk) after every successful run, and by this rule, which the default target holds
# when the workflow finds stale files as it is read, for the runs that call no hook
# (Snakemake calls none when it has nothing to do).  Its output is named by the list of
# those files, so a new stale file makes it a new target, whatever Snakemake's records say.
STALE_OUTPUTS = stale_outputs(RESULTS, current_outputs())
STALE_KEY = stale_key(STALE_OUTPUTS)


rule remove_stale_outputs:
    output:
        "logs/{study}/stale_outputs/{key}.txt",
    log:
        "logs/{study}/stale_outputs/{key}.log",
    localrule: True
    params:
        stale=STALE_OUTPUTS,
    run:
        _remove_stale(params.stale, output[0])
        shell("echo removed the stale outputs listed in {output} > {log}")
