# The same workflow on a SLURM cluster (README, "Outgrowing one machine"):
#   snakemake --workflow-profile workflow/profiles/slurm
# from the login node, in a checkout on the cluster's shared file system, with the pinned venv
# (pip install -r environment-slurm.lock: environment.lock plus snakemake-executor-plugin-slurm and its
# jobstep plugin).  Snakemake itself stays
# on the login node and submits every job (`all` aside, which runs nothing) with sbatch; each study chunk
# (rule study_chunk) is one cluster job, so raise a study's `chunks:` to spread a big sweep over more jobs.
# Tested against the one-node cluster of workflow/slurm/local_cluster.py (tests/test_slurm.py).
executor: slurm
jobs: 100 # at most this many SLURM jobs queued or running at once
latency-wait: 60 # s to wait for an output to appear on a shared file system
rerun-incomplete: true
retries: 1 # a job that fails (node failure, scancel, time limit) is submitted once more
printshellcmds: false

# Job status: `squeue`, not `sacct`.  sacct needs SLURM's accounting database; where the sacct binary
# exists but accounting is off (a small cluster, the local one), its queries fail and Snakemake waits
# forever after the jobs have finished.  squeue sees a finished job for MinJobAge seconds (the plugin
# needs MinJobAge >= 3 x the first interval below, else it falls back to sacct; check with
# `scontrol show config | grep MinJobAge`).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 2 # first status query 2 s after a submission (default 40)
# slurm-keep-successful-logs: true      # keep .snakemake/slurm_logs/ of jobs that succeeded too

# Resources: each rule's mem_mb, runtime (minutes) and threads (-> --cpus-per-task) as the rule declares
# them; these defaults for the rules that declare none.
default-resources:
  slurm_partition: "local" # CHANGE to a partition of your cluster (`sinfo -s` lists them)
  mem_mb: 2000
  runtime: 30
# slurm_account: "myaccount"              # if your cluster wants an account (`sacctmgr show user $USER`)
set-resources:
  study_chunk:
    mem_mb: 2000
    runtime: 60
