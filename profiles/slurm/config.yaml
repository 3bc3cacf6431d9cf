# Slurm runs with snakemake-executor-plugin-slurm (pip, pinned in requirements.txt):
#   snakemake --profile profiles/slurm
# Set your account and partition here or on the command line, e.g.
#   snakemake --profile profiles/slurm --default-resources slurm_account=abc123 slurm_partition=compute
# Threads come from the rules (config key `threads`), which the plugin turns into
# --cpus-per-task; memory (mem_mb) and runtime (minutes) come from the rules' resources:,
# with the defaults below for rules that set none.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
show-failed-logs: true
default-resources:
  mem_mb: 2000
  runtime: 30
  # slurm_account: <your account>
  # slurm_partition: <your partition>
# Rules marked `localrules:` in the Snakefile (the targets and the report, which only
# read JSON files) run on the submitting node with this many cores.
local-cores: 1
slurm-logdir: results/slurm_logs
