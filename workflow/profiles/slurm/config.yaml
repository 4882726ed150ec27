# Large sweeps on a SLURM cluster, unchanged workflow:
#   pip install snakemake-executor-plugin-slurm
#   snakemake --workflow-profile workflow/profiles/slurm
# Each study chunk (rule study_chunk) is one cluster job; raise a study's `chunks:` in config to
# spread a 10^6-point map over more jobs.  Resources come from the rules (mem_mb, runtime in min).
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
retries: 1
default-resources:
  slurm_partition: "standard" # set your partition
  mem_mb: 2000
  runtime: 30
set-resources:
  study_chunk:
    mem_mb: 2000
    runtime: 60
