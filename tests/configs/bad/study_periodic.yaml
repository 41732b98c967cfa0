# Bad config: a study name that ends in 20 or more repeats, which Snakemake refuses as a
# runaway wildcard (PeriodicWildcardError) once the DAG is built.
study: runabababababababababababababababababababab
