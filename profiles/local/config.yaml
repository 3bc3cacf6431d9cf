# Local runs: snakemake --profile profiles/local
# Two cores, as on the reference machine; a case uses config key threads.transfer of them.
cores: 2
printshellcmds: true
rerun-incomplete: true
# A failing case does not fail its job (metrics.json records it); keep-going covers the rest
# (a broken mesh of one resolution must not stop the other resolutions).
keep-going: true
show-failed-logs: true
